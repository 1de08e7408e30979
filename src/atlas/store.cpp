#include "taut/atlas/store.hpp"

#include <sqlite3.h>

#include <stdexcept>

namespace taut::atlas {

struct Store::Impl {
  sqlite3* db = nullptr;
  std::string path;

  void check(int rc, const char* what) const {
    if (rc != SQLITE_OK && rc != SQLITE_DONE && rc != SQLITE_ROW)
      throw std::runtime_error(path + ": " + what + ": " + sqlite3_errmsg(db));
  }
  void exec(const char* sql) const {
    char* message = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string text = message ? message : "?";
      sqlite3_free(message);
      throw std::runtime_error(path + ": " + text);
    }
  }
};

namespace {

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS runs (
  input TEXT NOT NULL, name TEXT NOT NULL, settings TEXT NOT NULL,
  knot_type TEXT, components INTEGER, vertices INTEGER,
  rop_p REAL, smooth_rop REAL, residual REAL, steps INTEGER, cpu_seconds REAL,
  termination TEXT, type_preserved INTEGER, rundir TEXT, error TEXT, machine TEXT,
  finished_at TEXT DEFAULT (datetime('now')),
  PRIMARY KEY (input, settings));
)";

constexpr const char* kColumns =
    "input, name, settings, knot_type, components, vertices, rop_p, smooth_rop, residual, steps, "
    "cpu_seconds, "
    "termination, type_preserved, rundir, error, machine";

std::string text(sqlite3_stmt* s, int i) {
  const auto* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

Row read_row(sqlite3_stmt* s) {
  Row r;
  r.input = text(s, 0);
  r.name = text(s, 1);
  r.settings = text(s, 2);
  r.knot_type = text(s, 3);
  r.components = sqlite3_column_int(s, 4);
  r.vertices = sqlite3_column_int(s, 5);
  r.ropelength = sqlite3_column_double(s, 6);
  r.smooth_ropelength = sqlite3_column_double(s, 7);
  r.residual = sqlite3_column_double(s, 8);
  r.steps = sqlite3_column_int64(s, 9);
  r.cpu_seconds = sqlite3_column_double(s, 10);
  r.termination = text(s, 11);
  r.type_preserved = sqlite3_column_int(s, 12) != 0;
  r.rundir = text(s, 13);
  r.error = text(s, 14);
  r.machine = text(s, 15);
  r.finished_at = text(s, 16);
  return r;
}

struct Statement {
  sqlite3_stmt* s = nullptr;
  Statement(const Store::Impl& impl, const std::string& sql) {
    impl.check(sqlite3_prepare_v2(impl.db, sql.c_str(), -1, &s, nullptr), "prepare");
  }
  ~Statement() { sqlite3_finalize(s); }
};

// Databases of an older taut have no machine column: added (empty in their rows).
void add_machine_column(const Store::Impl& impl) {
  Statement st(impl, "SELECT COUNT(*) FROM pragma_table_info('runs') WHERE name = 'machine'");
  impl.check(sqlite3_step(st.s), "table_info");
  if (sqlite3_column_int(st.s, 0) == 0) impl.exec("ALTER TABLE runs ADD COLUMN machine TEXT;");
}

}  // namespace

Store::Store(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  if (sqlite3_open_v2(path.c_str(), &impl_->db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK) {
    const std::string message = impl_->db ? sqlite3_errmsg(impl_->db) : "cannot open";
    sqlite3_close(impl_->db);
    impl_->db = nullptr;
    throw std::runtime_error(path + ": " + message);
  }
  sqlite3_busy_timeout(impl_->db, 10000);
  impl_->exec("PRAGMA journal_mode=WAL;");
  impl_->exec(kSchema);
  add_machine_column(*impl_);
}

Store::~Store() { sqlite3_close(impl_->db); }

std::optional<Row> Store::find(const std::string& input, const std::string& settings) const {
  Statement st(*impl_,
               std::string("SELECT ") + kColumns + ", finished_at FROM runs WHERE input = ?1 AND settings = ?2");
  sqlite3_bind_text(st.s, 1, input.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st.s, 2, settings.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st.s);
  impl_->check(rc, "select");
  if (rc != SQLITE_ROW) return std::nullopt;
  return read_row(st.s);
}

void Store::put(const Row& r) {
  Statement st(*impl_,
               std::string("INSERT OR REPLACE INTO runs (") + kColumns +
                   ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16)");
  int i = 1;
  for (const std::string* t : {&r.input, &r.name, &r.settings, &r.knot_type})
    sqlite3_bind_text(st.s, i++, t->c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(st.s, i++, r.components);
  sqlite3_bind_int(st.s, i++, r.vertices);
  for (double v : {r.ropelength, r.smooth_ropelength, r.residual})
    sqlite3_bind_double(st.s, i++, v);
  sqlite3_bind_int64(st.s, i++, r.steps);
  sqlite3_bind_double(st.s, i++, r.cpu_seconds);
  sqlite3_bind_text(st.s, i++, r.termination.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(st.s, i++, r.type_preserved ? 1 : 0);
  sqlite3_bind_text(st.s, i++, r.rundir.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st.s, i++, r.error.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st.s, i++, r.machine.c_str(), -1, SQLITE_TRANSIENT);
  impl_->check(sqlite3_step(st.s), "insert");
}

std::string Store::integrity() const {
  Statement st(*impl_, "PRAGMA integrity_check");
  std::string out;
  for (int rc; (rc = sqlite3_step(st.s)) == SQLITE_ROW;) out += (out.empty() ? "" : "; ") + text(st.s, 0);
  return out;
}

std::vector<Row> Store::rows() const {
  Statement st(*impl_, std::string("SELECT ") + kColumns + ", finished_at FROM runs ORDER BY name, settings");
  std::vector<Row> out;
  for (int rc; (rc = sqlite3_step(st.s)) == SQLITE_ROW;) out.push_back(read_row(st.s));
  return out;
}

}  // namespace taut::atlas
