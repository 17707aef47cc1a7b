#pragma once
// The figures of postproc/report_plots.py that the batch report places under a pose set.
#include <string>
#include <vector>

namespace pkm::postproc {

/// Whether the figure file `file` is one that postproc/report_plots.py draws for the set `set`:
/// "<set>_<kind>..." with a kind it draws per set (stiffness, reldiff_, fediff_, diagonal,
/// dominant_, elasticity_, band_, extrapolation), and no longer set name of `set_names` that
/// claims it (set "a" does not take "a_b_stiffness.png" of set "a_b"; a set named "pose" does
/// not take the chosen poses' "pose_<set>_<index>.png").
[[nodiscard]] bool is_set_figure(const std::string& file, const std::string& set,
                                 const std::vector<std::string>& set_names);

}  // namespace pkm::postproc
