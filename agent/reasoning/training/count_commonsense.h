// Counts the embedded reasoner's commonsense tables (agent/reasoning/commonsense.h)
// from ../shared/data: mp3d-rooms/mp3d_rooms_mpcat40_train.jsonl (the real MP3D
// rooms of the train split) and procthor/placement-annotations.json.
// `zsonbench train commonsense` writes the result to agent/reasoning/models/.
#pragma once

#include <string>

#include "agent/reasoning/commonsense.h"

namespace zsn::agent::reasoning {

// Errors (zsn::IoError, FormatError) name the missing or bad file.
CommonsenseTables CountCommonsense(const std::string& data_dir);

}  // namespace zsn::agent::reasoning
