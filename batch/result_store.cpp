#include "batch/result_store.hpp"

#include "batch/model_names.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "batch/record_check.hpp"
#include "core/atomic_file.hpp"

namespace pkm::batch {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + '"';
}

std::string num(double v) {
  return fmt::format("{}", v);
}

// `remedy` ends the message of a file that does not parse ("" for none).
json parse_json_file(const std::string& path, const std::string& what, const std::string& remedy = "") {
  std::ifstream in(path);
  if (!in) throw StoreError(fmt::format("{}: cannot read the {}: {}", path, what, std::strerror(errno)));
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw StoreError(fmt::format("corrupt {} {}: not valid JSON ({}){}", what, path, e.what(), remedy));
  }
}

constexpr const char* kRecordRemedy = "; delete the file to recompute that pose";

// A manifest's list of model names `field` (absent: none).
std::vector<std::string> manifest_names(const json& m, const char* field, const std::string& path) {
  if (!m.contains(field)) return {};
  const json& v = m[field];
  if (!v.is_array() || !std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_string(); })) {
    throw StoreError(fmt::format("{}: corrupt store manifest: {} is {}, not a list of model names", path, field,
                                 v.dump().substr(0, 80)));
  }
  return v.get<std::vector<std::string>>();
}

}  // namespace

ResultStore::ResultStore(ResultStore&& o) noexcept
    : dir_(std::move(o.dir_)),
      id_(std::move(o.id_)),
      rows_(std::move(o.rows_)),
      status_(std::move(o.status_)),
      lock_fd_(o.lock_fd_),
      mutex_(std::move(o.mutex_)) {
  o.lock_fd_ = -1;
}

ResultStore& ResultStore::operator=(ResultStore&& o) noexcept {
  if (this != &o) {
    if (lock_fd_ >= 0) ::close(lock_fd_);
    dir_ = std::move(o.dir_);
    id_ = std::move(o.id_);
    rows_ = std::move(o.rows_);
    status_ = std::move(o.status_);
    lock_fd_ = o.lock_fd_;
    mutex_ = std::move(o.mutex_);
    o.lock_fd_ = -1;
  }
  return *this;
}

ResultStore::~ResultStore() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

ResultStore ResultStore::open_for_batch(const std::string& dir, const StoreIdentity& id) {
  return open(dir, &id, true);
}

ResultStore ResultStore::open_existing(const std::string& dir) {
  return open(dir, nullptr, false);
}

ResultStore ResultStore::open(const std::string& dir, const StoreIdentity* id, bool lock) {
  ResultStore s;
  s.dir_ = dir;
  const fs::path root(dir);
  const fs::path manifest = root / kManifestName;
  std::error_code ec;
  const bool exists = fs::exists(root, ec);
  if (exists && !fs::is_directory(root, ec)) throw StoreError(fmt::format("{}: exists and is not a folder", dir));
  const bool empty = !exists || fs::is_empty(root, ec);
  if (empty) {
    if (id == nullptr) throw StoreError(fmt::format("{}: no results store here (no {})", dir, kManifestName));
    fs::create_directories(root / "records", ec);
    if (ec) throw StoreError(fmt::format("{}: cannot create the results folder: {}", dir, ec.message()));
    s.id_ = *id;
    json m = {{"format", kStoreFormat},
              {"format_version", kStoreFormatVersion},
              {"case_hash", id->case_hash},
              {"case_name", id->case_name},
              {"case_path", id->case_path},
              {"models", id->models},
              {"sensitivity_models", id->sensitivity_models},
              {"program", "pkmfem"}};
    // Written only when some model records them, so a store without joint solids is unchanged.
    if (!id->joint_input_models.empty()) m["joint_input_models"] = id->joint_input_models;
    core::write_file_atomically(manifest.string(), [&](std::ostream& o) { o << m.dump(2) << '\n'; });
  } else {
    if (!fs::exists(manifest, ec)) {
      // For a batch the remedy is another --out; for a reader, another folder to read.
      throw StoreError(fmt::format(
          "{}: refusing a foreign folder: it is not empty and has no {} (not a pkmfem "
          "results store); {}",
          dir, kManifestName,
          id != nullptr ? "give --out a new or empty folder" : "give the folder a `pkmfem batch` wrote (its --out)"));
    }
    const json m = parse_json_file(manifest.string(), "store manifest");
    if (!m.is_object() || m.value("format", "") != kStoreFormat || !m.contains("case_hash") ||
        !m["case_hash"].is_string() || !m.contains("models") || !m["models"].is_array()) {
      throw StoreError(fmt::format("{}: corrupt store manifest: expected format \"{}\" with case_hash and models",
                                   manifest.string(), kStoreFormat));
    }
    if (m.value("format_version", 0) != kStoreFormatVersion) {
      throw StoreError(fmt::format("{}: store format version {} is not {}, the one this pkmfem reads",
                                   manifest.string(), m.value("format_version", 0), kStoreFormatVersion));
    }
    s.id_.case_hash = m["case_hash"].get<std::string>();
    s.id_.case_name = m.value("case_name", "");
    s.id_.case_path = m.value("case_path", "");
    s.id_.models = manifest_names(m, "models", manifest.string());
    s.id_.sensitivity_models = manifest_names(m, "sensitivity_models", manifest.string());
    s.id_.joint_input_models = manifest_names(m, "joint_input_models", manifest.string());
    if (id != nullptr && (id->case_hash != s.id_.case_hash || id->models != s.id_.models)) {
      throw StoreError(fmt::format(
          "{}: refusing a foreign results store: it belongs to case \"{}\" ({}) with hash {} and models [{}]; this "
          "case \"{}\" has hash {} and models [{}] (a changed [mechanism], [physical], [analytic], [fe] or [study] "
          "models); give --out another folder",
          dir, s.id_.case_name, s.id_.case_path, s.id_.case_hash, fmt::join(s.id_.models, ", "), id->case_name,
          id->case_hash, fmt::join(id->models, ", ")));
    }
    if (id != nullptr && id->joint_input_models != s.id_.joint_input_models) {
      throw StoreError(fmt::format(
          "{}: refusing a results store whose records keep the joint solids' inputs of the models [{}]; this pkmfem "
          "records them for [{}] (it was written by another version); give --out another folder",
          dir, fmt::join(s.id_.joint_input_models, ", "), fmt::join(id->joint_input_models, ", ")));
    }
    if (id != nullptr && id->sensitivity_models != s.id_.sensitivity_models) {
      throw StoreError(fmt::format(
          "{}: refusing a results store whose records keep the sensitivity of the models [{}]; this pkmfem records "
          "it for [{}] (it was written by another version); give --out another folder",
          dir, fmt::join(s.id_.sensitivity_models, ", "), fmt::join(id->sensitivity_models, ", ")));
    }
    fs::create_directories(root / "records", ec);
  }
  if (lock) {
    const std::string lp = (root / "pkmfem-store.lock").string();
    s.lock_fd_ = ::open(lp.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (s.lock_fd_ < 0) throw StoreError(fmt::format("{}: cannot open the lock file: {}", lp, std::strerror(errno)));
    if (::flock(s.lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      throw StoreError(fmt::format("{}: another pkmfem batch is writing to this results store", dir));
    }
  }
  const RecordWriter rows(s.dir_, s.id_);
  for (const auto& e : fs::directory_iterator(root / "records")) {
    const fs::path p = e.path();
    if (p.extension() != ".json") continue;  // temporaries of interrupted writes: *.json.tmp.<pid>
    const std::string key = p.stem().string();
    const PoseRecord r = s.check_record(p.string(), key);
    s.rows_[key] = rows.table_row(r);
    s.status_[key] = to_string(r.status);
  }
  return s;
}

PoseRecord ResultStore::check_record(const std::string& path, const std::string& key) const {
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) {
    throw StoreError(fmt::format("corrupt record {}: it is not a regular file (a folder?){}", path, kRecordRemedy));
  }
  const json r = parse_json_file(path, "record", kRecordRemedy);
  PoseRecord read;
  const std::string defect =
      record_defect(r, {key, id_.case_hash, id_.models, id_.sensitivity_models, id_.joint_input_models}, &read);
  if (!defect.empty()) throw StoreError(fmt::format("corrupt record {}: {}{}", path, defect, kRecordRemedy));
  return read;
}

bool ResultStore::has(const std::string& key) const {
  std::lock_guard<std::mutex> lock(*mutex_);
  return rows_.count(key) != 0;
}

std::size_t ResultStore::size() const {
  std::lock_guard<std::mutex> lock(*mutex_);
  return rows_.size();
}

namespace {

bool is_record_key(const std::string& key) {
  return key.size() == 16 && key.find_first_not_of("0123456789abcdef") == std::string::npos;
}

}  // namespace

RecordWriter::RecordWriter(std::string dir, StoreIdentity id) : dir_(std::move(dir)), id_(std::move(id)) {}

StoredRecord RecordWriter::write(const PoseRecord& record) const {
  StoredRecord w{record.key, to_string(record.status), {}};
  if (!is_record_key(w.key)) {
    throw StoreError(fmt::format("{}: record key \"{}\" is not 16 hex digits", dir_, w.key));
  }
  if (record.case_hash != id_.case_hash) {
    throw StoreError(fmt::format("{}: record {} of case hash {} does not belong to this store ({})", dir_, w.key,
                                 record.case_hash, id_.case_hash));
  }
  w.row = table_row(record);
  const std::string path = (fs::path(dir_) / "records" / (w.key + ".json")).string();
  core::write_file_atomically(path, [&](std::ostream& o) { o << to_json(record).dump() << '\n'; });
  return w;
}

void ResultStore::write_record(const PoseRecord& record) {
  const StoredRecord w = RecordWriter(dir_, id_).write(record);
  std::lock_guard<std::mutex> lock(*mutex_);
  rows_[w.key] = w.row;
  status_[w.key] = w.status;
}

void ResultStore::adopt(const StoredRecord& written) {
  if (!is_record_key(written.key)) {
    throw StoreError(fmt::format("{}: adopted record key \"{}\" is not 16 hex digits", dir_, written.key));
  }
  const fs::path path = fs::path(dir_) / "records" / (written.key + ".json");
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    throw StoreError(
        fmt::format("{}: a record reported written is not there (is the folder on a file system "
                    "every MPI rank sees?)",
                    path.string()));
  }
  std::lock_guard<std::mutex> lock(*mutex_);
  rows_[written.key] = written.row;
  status_[written.key] = written.status;
}

std::string ResultStore::status(const std::string& key) const {
  std::lock_guard<std::mutex> lock(*mutex_);
  const auto it = status_.find(key);
  return it == status_.end() ? std::string() : it->second;
}

PoseRecord ResultStore::read_record(const std::string& key) const {
  return check_record((fs::path(dir_) / "records" / (key + ".json")).string(), key);
}

void ResultStore::write_study(const json& study) const {
  core::write_file_atomically((fs::path(dir_) / "study.json").string(),
                              [&](std::ostream& o) { o << study.dump(1) << '\n'; });
}

json ResultStore::read_study() const {
  const std::string p = (fs::path(dir_) / "study.json").string();
  const json s = parse_json_file(p, "study file");
  if (!s.is_object() || !s.contains("sets") || !s.contains("poses") || s.value("case_hash", "") != id_.case_hash) {
    throw StoreError(fmt::format("{}: corrupt study file: expected sets, poses and case hash {}", p, id_.case_hash));
  }
  return s;
}

std::string ResultStore::table_header() const {
  std::string h = "set,index,i1,i2,key,configuration,q1_deg,q2_deg,q3_mm,status,errors";
  for (const auto& m : id_.models) {
    for (int i = 1; i <= 6; ++i) {
      for (int j = 1; j <= 6; ++j) h += fmt::format(",{}_K{}{}", m, i, j);
    }
    h += fmt::format(",{0}_ksi,{0}_min_eigenvalue,{0}_determinant,{0}_seconds", m);
  }
  for (const auto& c : comparison_names(id_.models)) {
    std::string n = c;
    n.replace(n.find(':'), 1, "_vs_");
    h += fmt::format(",{0}_max_relative_difference,{0}_disagreeing_entries", n);
    for (int i = 1; i <= 6; ++i) h += fmt::format(",{}_relative_difference_K{}{}", n, i, i);
  }
  return h + ",total_seconds";
}

std::string RecordWriter::table_row(const PoseRecord& r) const {
  std::string row = r.key + "," + geometry::to_string(r.configuration);
  const auto q = q_display(r);
  row += fmt::format(",{},{},{}", q[0], q[1], q[2]);
  std::string errors;
  for (const auto& e : r.errors) {
    if (!errors.empty()) errors += " | ";
    errors += e.model + ": " + e.type + ": " + e.message;
  }
  row += ',';
  row += std::string(to_string(r.status)) + "," + csv_quote(errors);
  const auto timing = [&](const std::string& name) {
    if (!r.timings) return std::string();
    const auto it = r.timings->find(name);
    return it == r.timings->end() ? std::string() : num(it->second);
  };
  for (const auto& m : id_.models) {
    const auto it = r.models.find(m);
    const ModelResult* mr = it == r.models.end() ? nullptr : &it->second;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        row += ',';
        row += mr ? num(mr->k(i, j)) : std::string();
      }
    }
    if (mr) {
      row += ',';
      row += num(mr->indices.ksi) + "," + num(mr->indices.eigenvalues[0]) + "," + num(mr->indices.determinant);
    } else {
      row += ",,,";
    }
    row += ',';
    row += timing(m);
  }
  for (const auto& c : comparison_names(id_.models)) {
    const auto it = r.comparisons.find(c);
    const ComparisonResult* cr = it == r.comparisons.end() ? nullptr : &it->second;
    row += ',';
    row += (cr ? num(cr->max_relative_difference) : "");
    row += ',';
    row += (cr ? num(cr->disagreeing_entries) : "");
    for (int i = 0; i < 6; ++i) {
      row += ',';
      row += cr ? num(cr->relative_difference(i, i)) : std::string();
    }
  }
  return row + "," + timing("total");
}

void ResultStore::write_table(const json& study) const {
  std::lock_guard<std::mutex> lock(*mutex_);
  const auto& sets = study.at("sets");
  core::write_file_atomically((fs::path(dir_) / "results.csv").string(), [&](std::ostream& o) {
    o << table_header() << '\n';
    for (const auto& p : study.at("poses")) {
      const auto it = rows_.find(p.at("key").get<std::string>());
      if (it == rows_.end()) continue;
      const std::size_t set = p.at("set").get<std::size_t>();
      o << sets.at(set).at("name").get<std::string>() << ',' << p.at("index").get<std::size_t>() << ','
        << p.at("i1").get<int>() << ',' << p.at("i2").get<int>() << ',' << it->second << '\n';
    }
  });
}

}  // namespace pkm::batch
