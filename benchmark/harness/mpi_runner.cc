#include "benchmark/harness/mpi_runner.h"

#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <utility>

#include "benchmark/harness/progress.h"
#include "benchmark/harness/suite_run.h"
#include "core/error.h"

namespace zsn::bench {
namespace {

// Message tags. Workers -> rank 0: kReady (nothing), kResult (a finished
// row), kFailed (a worker that cannot run rows: its error). Rank 0 ->
// workers: kWork (a row's two indices), kStop.
enum Tag : int { kReady = 1, kResult = 2, kFailed = 3, kWork = 4, kStop = 5 };

// A finished row as bytes: the two indices, then each line as its length and bytes.
std::string Encode(const RowItem& item, const RowOutput& out) {
  std::string b;
  auto put = [&b](uint64_t v) { b.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(item.config);
  put(item.episode);
  for (const std::string* s : {&out.row, &out.timing, &out.trajectory}) {
    put(s->size());
    b += *s;
  }
  return b;
}

std::pair<RowItem, RowOutput> Decode(const std::string& b, int from) {
  size_t at = 0;
  auto get = [&]() {
    uint64_t v = 0;
    if (at + sizeof v > b.size()) throw Error("MPI: a cut result message from rank " + std::to_string(from));
    std::memcpy(&v, b.data() + at, sizeof v);
    at += sizeof v;
    return v;
  };
  RowItem item;
  item.config = get();
  item.episode = get();
  RowOutput out;
  for (std::string* s : {&out.row, &out.timing, &out.trajectory}) {
    const uint64_t n = get();
    if (n > b.size() - at) throw Error("MPI: a cut result message from rank " + std::to_string(from));
    s->assign(b, at, n);
    at += n;
  }
  return {item, out};
}

void Send(const std::string& bytes, int to, int tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

// The next message from anyone (or from `from`): its bytes, sender and tag.
std::string Receive(int from, int* source, int* tag) {
  MPI_Status status;
  MPI_Probe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::string bytes(static_cast<size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  *source = status.MPI_SOURCE;
  *tag = status.MPI_TAG;
  return bytes;
}

void SendWork(const RowItem& item, int to) {
  const uint64_t v[2] = {item.config, item.episode};
  MPI_Send(v, 2, MPI_UINT64_T, to, kWork, MPI_COMM_WORLD);
}

// Rank 0: plans the run, hands out one row at a time to whichever worker is
// ready, records each finished row at once (a crash loses only the rows in
// flight) and writes the result files.
RunReport Coordinate(const Suite& suite, const RunOptions& options, int ranks) {
  const int workers = ranks - 1;
  std::string error;  // the run's first error: it stops handing out rows
  std::unique_ptr<SuiteRun> run;
  try {
    run = std::make_unique<SuiteRun>(suite, options);
    run->Prepare();
  } catch (const std::exception& e) {
    error = e.what();
  }
  const std::vector<RowItem> none;
  const std::vector<RowItem>& todo = run && error.empty() ? run->todo() : none;
  if (run && error.empty()) {
    for (const std::string& w : run->report().warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  Progress progress(run ? run->progress_label() + " (MPI)" : suite.name, todo.size(), options.progress && error.empty());
  size_t next = 0, finished = 0;
  int active = workers;
  while (active > 0) {
    int source = 0, tag = 0;
    const std::string bytes = Receive(MPI_ANY_SOURCE, &source, &tag);
    if (tag == kResult) {
      try {
        const auto [item, out] = Decode(bytes, source);
        if (error.empty()) {
          run->Record(item, out);
          progress.Tick(++finished);
        }
      } catch (const std::exception& e) {  // a full disk: stop handing out rows, keep what is on disk
        if (error.empty()) error = run->report().out_dir + ": the run stopped: " + e.what();
      }
    } else if (tag == kFailed) {
      if (error.empty()) error = "MPI rank " + std::to_string(source) + ": " + bytes;
    }
    if (error.empty() && next < todo.size() && tag != kFailed) {
      SendWork(todo[next++], source);
    } else {
      MPI_Send(nullptr, 0, MPI_BYTE, source, kStop, MPI_COMM_WORLD);
      --active;
    }
  }
  if (!error.empty()) throw Error(error);
  return run->Finish({{"workers", workers}, {"mpi_ranks", ranks}, {"mpi", MpiLibraryVersion()}});
}

// A worker rank: asks for rows, runs each, sends it back, until told to stop.
// Keeps the last few scenes it loaded (rows are handed out in suite order,
// so the next row is often on a scene it has).
void Work(const Suite& suite, const RunOptions& options) {
  std::unique_ptr<SuiteRun> run;
  std::string error;
  try {
    run = std::make_unique<SuiteRun>(suite, options);
  } catch (const std::exception& e) {
    error = e.what();  // rank 0 has most likely failed the same way; told when work comes
  }
  std::deque<std::pair<std::string, std::shared_ptr<const sim::SceneModel>>> scenes;
  constexpr size_t kScenesKept = 3;
  sim::RendererCache renderers;  // for the last scene's rows
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kReady, MPI_COMM_WORLD);
  for (;;) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    uint64_t v[2] = {0, 0};
    MPI_Recv(v, 2, MPI_UINT64_T, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (!error.empty()) {
      Send(error, 0, kFailed);
      continue;
    }
    const RowItem item{static_cast<size_t>(v[0]), static_cast<size_t>(v[1])};
    std::string path, load_error;
    std::shared_ptr<const sim::SceneModel> scene;
    try {
      path = run->ScenePath(item);
      for (const auto& [p, s] : scenes) {
        if (p == path) scene = s;
      }
      if (!scene) {
        scene = sim::SceneModel::Load(path);
        scenes.emplace_back(path, scene);
        if (scenes.size() > kScenesKept) scenes.pop_front();
      }
    } catch (const std::out_of_range&) {
      Send("row " + std::to_string(item.config) + "/" + std::to_string(item.episode) + " is not in this rank's suite",
           0, kFailed);
      continue;
    } catch (const std::exception& e) {
      load_error = e.what();
    }
    Send(Encode(item, run->Run(item, scene, load_error, &renderers)), 0, kResult);
  }
}

}  // namespace

MpiSession::MpiSession() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) {
    MPI_Init(nullptr, nullptr);
    owned_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (owned_) MPI_Finalize();
}

RunReport RunSuiteMpi(const Suite& suite, const RunOptions& options, const MpiSession& session) {
  if (options.workers > 1) {
    throw Error("--mpi runs one row at a time on each rank: leave out -j and start more ranks (mpirun -np N)");
  }
  if (session.size() < 2) return RunSuite(suite, options);  // one rank: it runs the rows itself
  if (session.rank() == 0) return Coordinate(suite, options, session.size());
  Work(suite, options);
  return {};
}

std::string MpiLibraryVersion() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING] = {0};
  int length = 0;
  MPI_Get_library_version(text, &length);
  std::string s(text, static_cast<size_t>(length));
  const size_t eol = s.find_first_of(",\n");
  return eol == std::string::npos ? s : s.substr(0, eol);
}

}  // namespace zsn::bench
