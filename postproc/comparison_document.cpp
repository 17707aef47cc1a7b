// The comparison report as one document (postproc/document.hpp), rendered for the terminal,
// as comparison.md and as comparison.html.
#include <fmt/format.h>

#include "postproc/comparison_report.hpp"
#include "postproc/detail/comparison_entries.hpp"
#include "postproc/document.hpp"

namespace pkm::postproc {

namespace {

using detail::entry_name;

std::string entry_verdict(const EntryComparison& e) {
  if (e.near_zero) return e.agrees ? "near zero, agrees" : "near zero, DIFFERS";
  return e.agrees ? "agrees" : "DIFFERS";
}

// "" for a step measured from the step before, else " (from BASE)".
std::string from_note(const StepEffect& e) {
  return e.from_previous ? std::string() : " (from " + e.relative_to + ")";
}

void add_header(Document& d, const ComparisonContext& ctx, const StiffnessComparison& c) {
  d.heading(1, "FE vs analytic stiffness: " + ctx.case_name);
  d.facts({
      {"case", {code(ctx.case_path)}},
      {"pose", {plain(ctx.pose)}},
      {"FE model", {plain(fmt::format("{} ({} DOFs, {:.3f} ms)", ctx.fe_model, ctx.fe_dofs, ctx.fe_seconds * 1e3))}},
      {"analytic model", {plain(ctx.analytic_model)}},
      {"convention", {plain(ctx.convention)}},
      {"units", {plain(ctx.units)}},
      {"order", {plain("x, y, z, u, v, w (forces then moments)")}},
      {"FE checks",
       {plain(fmt::format("symmetry {:.1e}, equilibrium residual {:.1e}, smallest eigenvalue {:.4g} ({})",
                          c.fe_symmetry_error, ctx.fe_equilibrium_residual, c.fe_min_eigenvalue,
                          c.fe_min_eigenvalue > 0 ? "positive definite" : "NOT positive definite"))}},
      {"tolerance",
       {plain(fmt::format("an entry agrees when |FE − analytic| ≤ {:.1e} |analytic|; entries below {:.0e} of the "
                          "largest are near zero",
                          c.options.relative_tolerance, c.options.significance))}},
  });
  d.paragraph({strong(fmt::format("{} of {} significant entries agree", c.significant_entries - c.disagreeing_entries,
                                  c.significant_entries)),
               plain(fmt::format(" (largest relative difference {:.3e}).", c.max_relative_difference))});
}

void add_entries(Document& d, const StiffnessComparison& c) {
  DocTable t{{{"entry", "", false},
              {"FE", "", true},
              {"analytic", "", true},
              {"FE − analytic", "", true},
              {"relative", "", true},
              {"verdict", "", false}},
             {},
             {}};
  detail::for_each_upper_entry(c, [&](int i, int j, const EntryComparison& e) {
    t.rows.push_back({entry_name(i, j), fmt::format("{:.6e}", e.fe), fmt::format("{:.6e}", e.analytic),
                      fmt::format("{:.3e}", e.absolute_difference),
                      e.near_zero ? "–" : fmt::format("{:+.3e}", e.relative_difference), entry_verdict(e)});
    t.row_class.emplace_back(e.agrees ? "ok" : "bad");
  });
  d.table(std::move(t));
}

void add_eigen(Document& d, const StiffnessComparison& c) {
  d.heading(2, "Eigenvalues and eigenvectors");
  DocTable t{{{"#", "", false},
              {"FE eigenvalue", "", true},
              {"paired analytic eigenvalue", "", true},
              {"alignment |v_FE·v_an|", "", true},
              {"FE eigenvector (x y z u v w)", "", false}},
             {},
             {}};
  for (int k = 0; k < 6; ++k) {
    const auto v = c.eigen.fe_vectors.col(k);
    t.rows.push_back(
        {std::to_string(k + 1), fmt::format("{:.5e}", c.eigen.fe_values[k]),
         fmt::format("{:.5e}", c.eigen.analytic_values[c.eigen.paired[static_cast<std::size_t>(k)]]),
         fmt::format("{:.6f}", c.eigen.alignment[k]),
         fmt::format("{:+.3f} {:+.3f} {:+.3f} {:+.3f} {:+.3f} {:+.3f}", v[0], v[1], v[2], v[3], v[4], v[5])});
  }
  d.table(std::move(t));
}

Inline why_item(const StepEffect& e) {
  Inline item{strong(e.label)};
  if (!e.from_previous) item.insert(item.end(), {plain(" (from "), strong(e.relative_to), plain(")")});
  item.push_back(
      plain(": " + e.assumption + ". " +
            (e.moved.empty() ? fmt::format("No entry moves by more than 0.1 % (the largest change is {:.3g} %).",
                                           100.0 * e.max_relative_change)
                             : fmt::format("Largest relative change {:.3g} %; moved: {}.",
                                           100.0 * e.max_relative_change, fmt::join(e.moved, ", ")))));
  return item;
}

void add_chain(Document& d, const std::vector<ChainEntry>& chain) {
  const std::vector<StepEffect> effects = chain_effects(chain);
  d.heading(2, "Where they differ and why");
  d.paragraph(
      {plain("From the paper's model to the physical FE beam model, one assumption at a time (all in the "
             "convention above):")});
  std::vector<Inline> why;
  for (const auto& e : effects) why.push_back(why_item(e));
  d.bullets(std::move(why));

  DocTable entries{{{"entry", "", false}}, {}, {}};
  for (const auto& st : chain) entries.columns.push_back({st.label, "", true});
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) {
      std::vector<std::string> row{entry_name(i, j)};
      for (const auto& st : chain) row.push_back(fmt::format("{:.5e}", st.stiffness(i, j)));
      entries.rows.push_back(std::move(row));
    }
  }
  d.table(std::move(entries));

  d.paragraph(
      {plain("Eigenvalues of each step, ascending (of the symmetric part), with the change from the step "
             "before or the one named (the weakest paired with the weakest):")});
  DocTable eig{{{"step", "", false}}, {}, {}};
  for (int k = 1; k <= 6; ++k) eig.columns.push_back({fmt::format("λ{}", k), "", true});
  for (const auto& e : effects) {
    std::vector<std::string> row{e.label + from_note(e)};
    for (std::size_t k = 0; k < 6; ++k)
      row.push_back(fmt::format("{:.4e} ({:+.3g} %)", e.eigenvalues[k], 100.0 * e.eigenvalue_change[k]));
    eig.rows.push_back(std::move(row));
  }
  d.table(std::move(eig));
}

}  // namespace

Document comparison_document(const ComparisonContext& ctx, const StiffnessComparison& c) {
  Document d;
  d.title = "pkmfem comparison " + ctx.case_name;
  add_header(d, ctx, c);
  add_entries(d, c);
  add_eigen(d, c);
  if (!ctx.chain.empty()) add_chain(d, ctx.chain);
  if (!ctx.files.empty()) {
    d.heading(2, "Files");
    std::vector<Inline> files;
    for (const auto& f : ctx.files) files.push_back({code(f)});
    d.bullets(std::move(files));
  }
  return d;
}

}  // namespace pkm::postproc
