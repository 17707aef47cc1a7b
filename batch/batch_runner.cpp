#include "batch/batch_runner.hpp"
#include "batch/stop_request.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>
#include <stdexcept>
#include <thread>

#include "casefile/case_error.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"
#include "postproc/leg_vtk.hpp"

namespace pkm::batch {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json make_study_json(const casefile::CaseFile& c, const std::vector<StudyPose>& poses) {
  json sets = json::array();
  for (const auto& s : c.study->pose_sets) {
    const auto names = geometry::coordinate_names(s.configuration);
    json j = {{"name", s.name},
              {"kind", to_string(s.kind)},
              {"configuration", geometry::to_string(s.configuration)},
              {"coordinate_names", {names[0], names[1], names[2]}}};
    if (s.kind == casefile::PoseSet::Kind::subworkspace) j["grid"] = s.grid;
    if (s.kind == casefile::PoseSet::Kind::random || s.kind == casefile::PoseSet::Kind::boundary) j["count"] = s.count;
    if (s.kind == casefile::PoseSet::Kind::boundary) j["slices"] = s.slices;
    if (s.kind == casefile::PoseSet::Kind::random) j["seed"] = s.seed;
    sets.push_back(j);
  }
  json list = json::array();
  for (const auto& p : poses)
    list.push_back({{"set", p.set}, {"index", p.index}, {"i1", p.i1}, {"i2", p.i2}, {"key", p.key}});
  std::vector<std::string> models;
  for (const auto m : c.study->models) models.emplace_back(to_string(m));
  json fe_options = {{"beam_theory", casefile::to_string(c.fe.beam_theory)},
                     {"elements_per_link", c.fe.elements_per_link},
                     {"joint_springs", mesh::to_string(c.fe.joint_springs)},
                     {"poisson_ratio", c.fe.poisson_ratio}};
  if (c.fe.joint_springs == mesh::JointRepresentation::contact_tangent_solids) {
    // The load state the joints' contact tangents belong to (pipeline/joint_solids.hpp).
    // From a joint stiffness file: its tangents, at its preload.
    if (!c.joint_contact_tangents.empty()) {
      fe_options["joint_contact"] = {{"link_load", mesh::name(c.fe.joint_contact_link_load)},
                                     {"preload_n", c.joint_contact_tangents.front().preload_n},
                                     {"source", c.joint_stiffness_file}};
    } else {
      fe_options["joint_contact"] = {{"link_load", mesh::name(c.fe.joint_contact_link_load)},
                                     {"preload_n", c.joints.contact.preload_n},
                                     {"clearance_m", c.joints.contact.clearance_m},
                                     {"penalty_factor", c.joints.contact.penalty_factor},
                                     {"level", c.joints.contact.level},
                                     {"source", "[joints]"}};
    }
  }
  return {{"case_hash", hex64(c.study->content_hash)},
          {"case_name", c.name},
          {"case_path", c.path},
          {"description", c.description},
          {"models", models},
          {"compare_tolerance", c.study->compare_tolerance},
          {"check_limits", c.study->check_limits},
          {"vtk", c.study->outputs.vtk},
          {"joint_stiffness_file", c.joint_stiffness_file},
          {"joint_stiffnesses_n_per_m",
           {{"ksp", c.physical.s_joint_stiffness_n_per_m}, {"krp", c.physical.r_joint_stiffness_n_per_m}}},
          {"analytic_options",
           {{"reference_point", analytic::to_string(c.analytic.reference_point)},
            {"homogenisation", analytic::to_string(c.analytic.homogenisation)},
            {"link_section", analytic::to_string(c.analytic.section)},
            {"characteristic_length_m", c.analytic.characteristic_length_m}}},
          {"fe_options", fe_options},
          {"program", "pkmfem"},
#ifdef PKMFEM_VERSION
          {"version", PKMFEM_VERSION},
#endif
          {"sets", sets},
          {"poses", list}};
}

const casefile::CaseFile& require_study(const casefile::CaseFile& c) {
  if (!c.study)
    throw casefile::CaseError(fmt::format("{}: no [study] section: a batch needs one (docs/batch.md)", c.path));
  return c;
}

}  // namespace

StoreIdentity store_identity(const casefile::CaseFile& c) {
  StoreIdentity id;
  id.case_hash = hex64(c.study->content_hash);
  id.case_name = c.name;
  id.case_path = c.path;
  for (const auto m : c.study->models) {
    id.models.emplace_back(to_string(m));
    if (c.study->sensitivity && casefile::records_sensitivity(m)) id.sensitivity_models.emplace_back(to_string(m));
    if (records_joint_inputs(c, m)) id.joint_input_models.emplace_back(to_string(m));
  }
  return id;
}

void validate(const BatchOptions& o) {
  if (o.jobs > 1024)
    throw core::Error(core::ErrorKind::input, fmt::format("batch: jobs = {} is more than 1024", o.jobs));
  if (o.progress < -1 || o.progress > 1)
    throw core::Error(core::ErrorKind::input, fmt::format("batch: progress = {}", o.progress));
}

json BatchSummary::to_json() const {
  return {{"poses", poses},         {"distinct", distinct},
          {"skipped", skipped},     {"evaluated", evaluated},
          {"remaining", remaining}, {"ok", ok},
          {"partial", partial},     {"failed", failed},
          {"seconds", seconds},     {"interrupted", interrupted},
          {"workers", workers}};
}

BatchSession::BatchSession(const casefile::CaseFile& c, const std::string& dir, const BatchOptions& o)
    : case_(require_study(c)),
      options_(o),
      poses_(study_poses(c)),
      evaluator_(c),
      store_(ResultStore::open_for_batch(dir, store_identity(c))) {
  validate(o);
  study_ = make_study_json(c, poses_);
  store_.write_study(study_);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    if (!seen.insert(poses_[i].key).second) continue;
    if (store_.has(poses_[i].key)) {
      ++skipped_;
    } else {
      todo_.push_back(i);
    }
  }
  if (c.study->outputs.vtk) core::create_folders((fs::path(dir) / "vtk").string());
  const std::size_t total = o.max_new_poses == 0 ? todo_.size() : std::min(todo_.size(), o.max_new_poses);
  const bool tty = o.progress == 1 || (o.progress == -1 && o.log == &std::cerr && ::isatty(STDERR_FILENO) != 0);
  progress_ = std::make_unique<BatchProgress>(total, tty, o.log);
  if (o.log != nullptr) {
    *o.log << fmt::format(
        "batch: case \"{}\" (hash {}), {} poses in {} sets, {} distinct, {} already in {}, {} to run\n", c.name,
        hex64(c.study->content_hash), poses_.size(), c.study->pose_sets.size(), seen.size(), skipped_, dir, total);
  }
}

std::string BatchSession::vtk_path(const StudyPose& p) const {
  if (!case_.study->outputs.vtk) return {};
  return (fs::path(store_.directory()) / "vtk" / vtk_file_name(p.key, "")).string();
}

void BatchSession::record(const PoseRecord& r) {
  store_.write_record(r);
  const std::size_t n = evaluated_.fetch_add(1) + 1;
  progress_->advance(r.status != PoseStatus::ok);
  table_at_tenths(n);
}

void BatchSession::adopt(const StoredRecord& written) {
  store_.adopt(written);
  const std::size_t n = evaluated_.fetch_add(1) + 1;
  progress_->advance(written.status != "ok");
  table_at_tenths(n);
}

void BatchSession::table_at_tenths(std::size_t evaluated) {
  const std::size_t tenth = std::max<std::size_t>(1, todo_.size() / 10);
  if (evaluated % tenth == 0) store_.write_table(study_);
}

void BatchSession::write_table_at_stop() {
  store_.write_table(study_);
  if (options_.log != nullptr) {
    *options_.log << fmt::format(
        "\nbatch: stop requested: no more poses are handed out; results.csv written over the {} stored poses; "
        "waiting up to {} s for the running ones\n",
        store_.size(), kStopGraceSeconds);
  }
}

void BatchSession::write_table_after_stop() {
  store_.write_table(study_);
  if (options_.log != nullptr) {
    *options_.log << fmt::format(
        "\nbatch: interrupted: the running poses did not finish within {} s and are abandoned; {} evaluated, "
        "results.csv written over the {} stored poses; rerun the same command to finish\n",
        kStopGraceSeconds, evaluated_.load(), store_.size());
  }
}

BatchSummary BatchSession::finish(bool interrupted, unsigned workers) {
  progress_->finish();
  store_.write_table(study_);
  BatchSummary s;
  s.poses = poses_.size();
  s.skipped = skipped_;
  s.evaluated = evaluated_.load();
  s.workers = workers;
  std::set<std::string> seen;
  for (const auto& p : poses_) {
    if (!seen.insert(p.key).second) continue;
    const std::string st = store_.status(p.key);
    if (st.empty()) ++s.remaining;
    if (st == "ok") ++s.ok;
    if (st == "partial") ++s.partial;
    if (st == "failed") ++s.failed;
  }
  s.distinct = seen.size();
  s.interrupted = interrupted || s.remaining > 0;
  if (case_.study->outputs.vtk) {
    // One .pvd per pose set over its poses (time = pose index): <set>.pvd of the beam legs,
    // <set>.solid.pvd of the solid legs (set names have no dot); none for a model not run.
    const fs::path vtk_dir = fs::path(store_.directory()) / "vtk";
    for (std::size_t si = 0; si < case_.study->pose_sets.size(); ++si) {
      for (const std::string_view variant :
           {"", "solid", "solid_reduced", "beam_joint_solids", "solid_reduced_joint_solids"}) {
        std::vector<postproc::PvdEntry> entries;
        for (const auto& p : poses_) {
          if (p.set != si) continue;
          const std::string file = vtk_file_name(p.key, variant);
          if (fs::exists(vtk_dir / file)) {
            entries.push_back({static_cast<double>(p.index), file,
                               fmt::format("{} pose {}{}", case_.study->pose_sets[si].name, p.index,
                                           variant.empty() ? "" : fmt::format(" ({} leg)", variant))});
          }
        }
        if (entries.empty()) continue;
        const std::string& set_name = case_.study->pose_sets[si].name;
        const std::string name = variant.empty() ? set_name : fmt::format("{}.{}", set_name, variant);
        postproc::write_pvd((vtk_dir / (name + ".pvd")).string(), entries);
      }
    }
  }
  s.seconds = core::seconds_since(start_);
  if (options_.log != nullptr) {
    *options_.log << fmt::format(
        "batch: {} evaluated in {}, {} skipped (already stored); study: {} ok, {} partial, {} failed, {} remaining{}\n",
        s.evaluated, format_duration(s.seconds), s.skipped, s.ok, s.partial, s.failed, s.remaining,
        s.interrupted ? " (interrupted: rerun the same command to finish)" : "");
  }
  return s;
}

std::pair<std::size_t, std::size_t> WorkQueue::take(std::size_t chunk) {
  if (stopped_) return {n_, n_};
  const std::size_t first = next_.fetch_add(chunk);
  if (first >= n_) return {n_, n_};
  return {first, std::min(n_, first + chunk)};
}

void run_local_workers(BatchSession& session, WorkQueue& queue, unsigned threads, bool one_openmp_thread) {
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    // Gmsh and CHOLMOD use OpenMP. Every thread that opens a parallel region gets its own
    // pool of spinning OpenMP threads, so with several workers the pools busy-wait on each
    // other's cores (2 workers on 2 cores: 7x slower). One OpenMP thread per worker.
    if (threads > 1 || one_openmp_thread) omp_set_num_threads(1);
    try {
      for (;;) {
        const auto [first, last] = queue.take(1);
        if (first == last) return;
        const StudyPose& p = session.poses()[session.todo()[first]];
        session.record(session.evaluator().evaluate(p, session.vtk_path(p)));
      }
    } catch (...) {  // a store write failing (disk full): stop everyone, report once
      queue.stop();
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

BatchSummary run_batch(const casefile::CaseFile& c, const std::string& dir, const BatchOptions& o) {
  validate(o);
  install_stop_handlers();
  BatchSession session(c, dir, o);
  const unsigned threads = o.jobs == 0 ? std::max(1U, std::thread::hardware_concurrency()) : o.jobs;
  WorkQueue queue(session.todo().size(), o.max_new_poses);
  {
    StopWatchdog watchdog(
        [&] {
          queue.stop();
          session.write_table_at_stop();
        },
        [&] { session.write_table_after_stop(); });
    run_local_workers(session, queue, threads);
    watchdog.finished();
  }
  return session.finish(stop_requested(), threads);
}

}  // namespace pkm::batch
