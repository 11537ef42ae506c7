// What the binary was built from, for run records (run.json) and --version:
// the git revision at build time (cmake/git_revision.cmake regenerates it at
// every build; "-dirty" when tracked files differed from HEAD).
#pragma once

namespace zsn::bench {

const char* GitRevision();

}  // namespace zsn::bench
