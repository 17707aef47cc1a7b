#pragma once
// What `pkmfem joints` reports: the convergence of the bonded joint stiffness over the mesh
// levels, the Richardson estimates and the values used, the contact load-deflection curves
// (interface = "contact"), the values against the paper's Table 2 and the change of K10. One
// document (postproc/document.hpp) gives the terminal's text and the Markdown report beside the
// joint stiffness file; the JSON is the same content for machines.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "casefile/case_file.hpp"
#include "casefile/joint_stiffness_file.hpp"
#include "joints/joint_extraction.hpp"
#include "joints/joint_k10_change.hpp"
#include "postproc/document.hpp"

namespace pkm::apps {

struct JointsReport {
  const casefile::CaseFile* c = nullptr;
  const joints::JointExtraction* x = nullptr;
  const casefile::JointStiffnessFile* file = nullptr;
  const joints::K10Change* k10 = nullptr;
  double total_seconds = 0.0;
  std::vector<std::string> files;  ///< the joint stiffness file, the report, the VTK files
};

[[nodiscard]] postproc::Document joints_document(const JointsReport& s);
[[nodiscard]] nlohmann::json joints_json(const JointsReport& s);

}  // namespace pkm::apps
