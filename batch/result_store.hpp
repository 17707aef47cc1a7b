#pragma once
// The results store of a batch: a folder holding one JSON record per pose (keyed by the
// case's content hash and the pose, batch/study_poses.hpp), a manifest naming the case it
// belongs to, the study's pose list and a CSV table of every finished pose. Every file is
// written atomically (temporary + rename), so an interrupted batch leaves only complete
// records, and a rerun skips them. Layout and formats: docs/batch.md.
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>
#include "batch/pose_record.hpp"
#include "core/error.hpp"

namespace pkm::batch {

/// A results folder that cannot be used: not a pkmfem store, made by another case, a corrupt
/// manifest or record, or locked by another running batch. The message names the folder or
/// file, what is wrong and what to do. Kind io: the folder given cannot serve as this store.
class StoreError : public core::Error {
 public:
  explicit StoreError(const std::string& message) : core::Error(core::ErrorKind::io, message) {}
};

inline constexpr const char* kStoreFormat = "pkmfem-batch-store";
inline constexpr int kStoreFormatVersion = 1;
inline constexpr const char* kManifestName = "pkmfem-store.json";

/// What a store belongs to: its manifest.
struct StoreIdentity {
  std::string case_hash;  ///< hex64 of casefile::StudySpec::content_hash
  std::string case_name;
  std::string case_path;            ///< as given when the store was created (informative)
  std::vector<std::string> models;  ///< casefile::StudyModel names, study order
  /// The models whose results carry a "sensitivity" block ([study] sensitivity).
  std::vector<std::string> sensitivity_models;
  /// Of those, the models whose "sensitivity" also carries "joint_inputs" (bonded joint solids).
  std::vector<std::string> joint_input_models;
};

/// What the store keeps of a written record: its key, status and the record's part of the
/// CSV row (results.csv).
struct StoredRecord {
  std::string key;
  std::string status;
  std::string row;
};

/// The record-writing half of a store, without the folder's lock or its scan: used by the
/// store itself and by a process that does not own the store (an MPI rank >= 1 writing the
/// records it evaluates into the folder rank 0 opened, which then only adopts their entries;
/// batch/mpi_runner.hpp). Stateless after construction, so thread-safe.
class RecordWriter {
 public:
  RecordWriter(std::string dir, StoreIdentity id);
  /// Checks the record's key (16 hex digits) and case hash (this store's), writes
  /// records/<key>.json atomically and returns its entry. Throws StoreError otherwise.
  [[nodiscard]] StoredRecord write(const PoseRecord& record) const;
  /// The record's part of its CSV row (columns: docs/batch.md, "Table").
  [[nodiscard]] std::string table_row(const PoseRecord& record) const;

 private:
  std::string dir_;
  StoreIdentity id_;
};

class ResultStore {
 public:
  /// Opens `dir` for a batch of the case `id`, creating it (and its manifest) when it does
  /// not exist or is empty. Refuses (StoreError): a non-empty folder without a manifest
  /// (foreign), a manifest that is not valid JSON of this format (corrupt), a manifest of
  /// another case hash or model list (foreign), any record that does not parse or whose
  /// key, format or case hash is wrong (corrupt, naming the file), and a folder locked by
  /// another running batch. Temporary files of interrupted writes are ignored.
  static ResultStore open_for_batch(const std::string& dir, const StoreIdentity& id);

  /// Opens an existing store read-only (for reports), with the same checks but no lock.
  static ResultStore open_existing(const std::string& dir);

  ResultStore(ResultStore&&) noexcept;
  ResultStore& operator=(ResultStore&&) noexcept;
  ~ResultStore();

  [[nodiscard]] const StoreIdentity& identity() const noexcept { return id_; }
  [[nodiscard]] const std::string& directory() const noexcept { return dir_; }
  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] std::size_t size() const;
  /// The status ("ok", "partial", "failed") of a stored record, "" when there is none.
  [[nodiscard]] std::string status(const std::string& key) const;

  /// Writes the record (atomically, records/<key>.json) and remembers its table row.
  /// Thread-safe. Throws StoreError if the record's key or case hash is not this store's.
  void write_record(const PoseRecord& record);

  /// Takes in a record that a RecordWriter of this store (another process) has written:
  /// remembers its row and status. Thread-safe. Throws StoreError if the key is not 16 hex
  /// digits or records/<key>.json does not exist.
  void adopt(const StoredRecord& written);

  /// Reads and checks records/<key>.json. Throws StoreError when missing or corrupt.
  [[nodiscard]] PoseRecord read_record(const std::string& key) const;

  /// study.json: the pose list of the last batch (sets and, per pose, set/index/grid/key).
  void write_study(const nlohmann::json& study) const;
  [[nodiscard]] nlohmann::json read_study() const;

  /// results.csv over the poses of study.json that have a record, in study order: one row
  /// per (set, index). Columns: docs/batch.md, "Table". Atomic.
  void write_table(const nlohmann::json& study) const;

  /// The CSV header for this store's models (one line, no newline).
  [[nodiscard]] std::string table_header() const;

 private:
  ResultStore() = default;
  static ResultStore open(const std::string& dir, const StoreIdentity* id, bool lock);
  [[nodiscard]] PoseRecord check_record(const std::string& path, const std::string& key) const;

  std::string dir_;
  StoreIdentity id_;
  std::map<std::string, std::string> rows_;    ///< key -> record part of its CSV row
  std::map<std::string, std::string> status_;  ///< key -> record status
  int lock_fd_ = -1;
  mutable std::unique_ptr<std::mutex> mutex_ = std::make_unique<std::mutex>();
};

}  // namespace pkm::batch
