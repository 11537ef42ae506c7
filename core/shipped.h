// The files zsonbench ships with its code (models, prompts, commonsense
// tables, furniture priors, recipes, suites) are found wherever the command
// runs: a path given relative (as the defaults are, "agent/sbert/models/rooms")
// is looked up, in order, in the working folder, in $ZSN_HOME, in the install
// prefix beside the executable (<prefix>/bin/zsonbench ->
// <prefix>/share/zsonbench/), and in the source tree the build was made from.
// The first that exists is used; an absolute path is kept as it is.
// ZSN_IGNORE_SOURCE_TREE=1 leaves the source tree out (to check that an
// installed copy stands alone).
#pragma once

#include <string>
#include <vector>

namespace zsn::api {

// The path to open for `path` (itself when nothing is found, so the reader's
// error names what was asked for).
std::string ShippedPath(const std::string& path);
// The folders looked in, in order (for messages and `zsonbench --version`).
std::vector<std::string> ShippedRoots();

}  // namespace zsn::api
