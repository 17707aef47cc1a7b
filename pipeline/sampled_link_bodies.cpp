#include "pipeline/sampled_link_bodies.hpp"

#include <fmt/format.h>

#include <exception>
#include <iostream>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace pkm::pipeline {

std::shared_ptr<const fem::Superelement> sampled_link_superelement(const mesh::LinkBody& body) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const fem::Superelement>> kept;
  static std::map<std::string, std::exception_ptr> failed;
  const std::string key = mesh::identity(body);
  // Held while condensing: the other threads wait, and a body is condensed once.
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = kept.find(key); it != kept.end()) return it->second;
  if (const auto it = failed.find(key); it != failed.end()) std::rethrow_exception(it->second);
  fem::SuperelementReport report;
  fem::Superelement full;
  try {
    full = mesh::condense_link_body(body, &report);
  } catch (...) {
    failed.emplace(key, std::current_exception());
    throw;
  }
  auto s = std::make_shared<fem::Superelement>();
  s->name = std::move(full.name);
  s->boundary_positions = std::move(full.boundary_positions);
  s->boundary_num_dofs = std::move(full.boundary_num_dofs);
  s->stiffness = std::move(full.stiffness);
  s->free = full.free;
  s->anchor_dofs = std::move(full.anchor_dofs);
  s->loaded_dofs = std::move(full.loaded_dofs);
  std::cerr << fmt::format(
      "superelements: condensed {} for a Monte Carlo sample ({} DOFs to {} in {:.1f} s; "
      "its stiffness kept, in memory)\n",
      mesh::describe(body), report.model_dofs, s->num_boundary_dofs(), report.seconds);
  return kept.emplace(key, std::move(s)).first->second;
}

}  // namespace pkm::pipeline
