#pragma once
// The results of an atlas in SQLite: one row per run, keyed by (input, settings), so that a
// re-run skips what is done and a run with other settings gets rows of its own. Every row is
// written in its own transaction: killing the process loses at most the runs in flight, never a
// row half written.

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace taut::atlas {

struct Row {
  std::string input, name, settings;
  std::string knot_type;  ///< of the input ("" when it could not be identified)
  int components = 0, vertices = 0;
  double ropelength = 0;         ///< Rop_p of the final polygon
  double smooth_ropelength = 0;  ///< certified upper bound of the smoothed final curve
  double residual = 0;
  long steps = 0;
  double cpu_seconds = 0;
  /// The tightener's, or "failed" (the run failed) or "refused" (the input is not a curve: a bad
  /// file, an unknown name), with `error` set.
  std::string termination;
  bool type_preserved = false;  ///< the final curve has the input's invariants
  std::string rundir;
  std::string error;  ///< why the run failed ("" when it did not)
  std::string machine;  ///< what ran it (atlas::machine_description)
  std::string finished_at;  ///< when the row was stored (UTC, by the database; read only)
};

/// Whether a stored row needs no new run: a finished run or a refused input (neither changes by
/// running again). A failed run is tried again by the next atlas (a worker that died, a binary
/// that was being rebuilt, a full disk).
inline bool needs_no_rerun(const Row& row) { return row.termination != "failed"; }

class Store {
 public:
  /// Opens (creating when needed) the database; throws std::runtime_error naming the file.
  explicit Store(const std::string& path);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  /// The finished row of this input with these settings, if there is one.
  std::optional<Row> find(const std::string& input, const std::string& settings) const;
  /// Inserts or replaces the row of (input, settings).
  void put(const Row& row);
  /// SQLite's integrity check of the file: "ok", or what is wrong.
  std::string integrity() const;
  /// All rows, ordered by name.
  std::vector<Row> rows() const;

  struct Impl;  ///< the SQLite handle (src/atlas/store.cpp)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace taut::atlas
