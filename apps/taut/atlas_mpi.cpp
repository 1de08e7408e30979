#include "atlas_mpi.hpp"

#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"

#ifdef TAUT_HAVE_MPI
#include <mpi.h>
#endif

namespace taut::cli {

#ifdef TAUT_HAVE_MPI
namespace {

enum Tag { kReady = 1, kResult = 2, kJob = 3, kStop = 4 };

void send(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive(int from, int& tag, int& source) {
  MPI_Status status;
  MPI_Probe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  tag = status.MPI_TAG;
  source = status.MPI_SOURCE;
  return text;
}

int coordinate(int ranks, const std::string& db, const std::vector<std::string>& inputs,
               const std::string& settings,
               const std::function<std::string(const atlas::Row&)>& describe) {
  std::vector<atlas::Job> pending;
  std::unique_ptr<atlas::Store> store;
  int code = kExitOk;
  try {
    store = std::make_unique<atlas::Store>(db);
    for (const auto& j : atlas::expand_inputs(inputs))
      if (const auto row = store->find(j.input, settings); !row || !atlas::needs_no_rerun(*row)) pending.push_back(j);
    std::cout << fmt::format("coordinator: {} runs for {} workers\n", pending.size(), ranks - 1)
              << std::flush;
  } catch (const std::exception& e) {
    std::cerr << "taut atlas: " << e.what() << "\n";
    pending.clear();
    code = kExitBadInput;
  }
  size_t next = 0;
  int failed = 0, refusals = 0;
  for (int working = ranks - 1; working > 0;) {
    int tag = 0, source = 0;
    const std::string text = receive(MPI_ANY_SOURCE, tag, source);
    if (tag == kResult) {
      const atlas::Row row = row_from_json(nlohmann::json::parse(text));
      // An interrupted run is not a result: the next atlas resumes it from its checkpoint.
      if (row.termination != "interrupted" && code == kExitOk) {
        try {
          store->put(row);
          failed += !row.error.empty();
          refusals += row.termination == "refused";
          if (row.termination == "refused") std::cerr << row.error << "\n";
          std::cout << describe(row) << std::endl;
        } catch (const std::runtime_error& e) {  // a full disk: hand out no more jobs
          std::cerr << "taut atlas: " << e.what() << "\ntaut atlas: the rows stored before are kept; make room "
                       "and run the same command again to go on\n";
          code = kExitRunFailed;
          next = pending.size();
        }
      }
    }
    if (next < pending.size()) {
      send(nlohmann::json{{"input", pending[next].input}, {"name", pending[next].name}}.dump(),
           source, kJob);
      ++next;
    } else {
      send("", source, kStop);
      --working;
    }
  }
  if (store) std::cout << fmt::format("done: {} rows in {}\n", store->rows().size(), db);
  return code != kExitOk ? code : refusals ? kExitBadInput : failed ? kExitRunFailed : kExitOk;
}

void work(const std::function<atlas::Row(const atlas::Job&)>& runner) {
  send("", 0, kReady);
  for (;;) {
    int tag = 0, source = 0;
    const std::string text = receive(0, tag, source);
    if (tag == kStop) return;
    const nlohmann::json j = nlohmann::json::parse(text);
    atlas::Row row;
    try {
      row = runner({j["input"], j["name"]});
    } catch (const std::exception& e) {
      row.input = j["input"];
      row.name = j["name"];
      row.termination = "failed";
      row.error = e.what();
    }
    send(row_to_json(row).dump(), 0, kResult);
  }
}

}  // namespace

int run_atlas_mpi(const std::string& db, const std::vector<std::string>& inputs,
                  const std::string& settings,
                  const std::function<atlas::Row(const atlas::Job&)>& runner,
                  const std::function<std::string(const atlas::Row&)>& describe) {
  MPI_Init(nullptr, nullptr);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int code = kExitOk;
  if (ranks < 2) {
    if (rank == 0) std::cerr << "taut atlas --mpi: needs at least 2 ranks (mpirun -np N, N >= 2)\n";
    code = kExitBadInput;
  } else if (rank == 0) {
    code = coordinate(ranks, db, inputs, settings, describe);
  } else {
    work(runner);
  }
  MPI_Finalize();
  return code;
}

#else

int run_atlas_mpi(const std::string&, const std::vector<std::string>&, const std::string&,
                  const std::function<atlas::Row(const atlas::Job&)>&,
                  const std::function<std::string(const atlas::Row&)>&) {
  std::cerr
      << "taut atlas --mpi: this taut was built without MPI (install libopenmpi-dev and rebuild)\n";
  return kExitBadInput;
}

#endif

}  // namespace taut::cli
