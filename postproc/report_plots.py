#!/usr/bin/python3
"""Figures of `pkmfem report` (postproc/report_builder.hpp), with matplotlib.

Usage: report_plots.py REPORT_DATA_JSON FIGURE_DIR

Reads the report data that pkmfem writes (report_data.json) and writes, as PNG and SVG:
  <set>_stiffness        kx..kw over the two pose angles for every model side by side
                         (grid sets; the paper's Figs. 8 and 9 show the same surfaces)
  <set>_reldiff_<fe>_vs_<an>  the relative difference (fe - an)/|an| of each diagonal entry
  <set>_fediff_<a>_vs_<b>     the same between two FE models, (a - b)/|b| (the solid leg vs
                              the beam leg: where the beam idealisation holds)
  <set>_diagonal         kx..kw against the pose index (list, random and boundary sets)
  pose_<set>_<index>     heat maps of the 6x6 of each model and of the relative difference
  <set>_dominant_<model>      the input with the largest |elasticity| at each pose, for each
                              diagonal entry (grid sets of a study with [study] sensitivity)
  <set>_elasticity_<model>    the elasticities (p/K) dK/dp of kx..kw over the grid for the four
                              inputs that move them most
  <set>_band_<model>          the first-order relative standard deviation sd(K)/K of kx..kw from
                              the case's [sensitivity] spread (with uncertain inputs)
  <set>_band_sections_<model> kx..kw along the grid's middle row and column: the entry at the
                              spread's centres with its band +/- 2 sd, and at the case's values;
                              with [study] monte_carlo_samples also the Monte Carlo's 2.5 and 97.5
                              percentiles
  <set>_band_surfaces_<model> kx..kw as surfaces over the two angles, as Figs. 8 and 9 draw them:
                              the entry at the spread's centres with its band +/- 2 sd as two
                              translucent surfaces (and the Monte Carlo percentiles as wireframes)
  <set>_mc_ratio_<model>      the Monte Carlo sd over the first-order sd of kx..kw (row 1) and the
                              Monte Carlo mean's shift from K at the centres in first-order sds
                              (row 2): 1 and 0 where the entry is linear in the inputs over their
                              spread ([study] monte_carlo_samples, analytic models)
  <set>_extrapolation    the Richardson-extrapolated solid leg (fe_solid_reduced_extrapolated): the
                         observed order of each eigenvalue over the grid (row 1), the estimated
                         error of the finest mesh, |lambda_fine - lambda*|/|lambda*| (row 2, where
                         extrapolated), and the change between the two finest meshes (row 3)
  convergence_<n>        mesh convergence of study n: |f_h - f_extrapolated| / |f_extrapolated| of
                         each eigenvalue against the element size (log-log, observed order in the
                         legend), and f_h / f_beam against the element size
Missing values (failed poses) are left blank. Uses Debian's python3-matplotlib.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ENTRIES = ["kx", "ky", "kz", "ku", "kv", "kw"]
AXES = ["x", "y", "z", "u", "v", "w"]


def arr(values, shape=None):
    a = np.array([math.nan if v is None else float(v) for v in values])
    return a.reshape(shape) if shape else a


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def grid_figures(s, models, comps, out):
    n1, n2 = s["grid"]
    names = s["coordinate_names"]
    a1, a2 = np.array(s["axis1_deg"], float), np.array(s["axis2_deg"], float)
    shown = [m for m in models if any(v is not None for v in s["diagonal"][m][0])]
    if shown:
        fig, axs = plt.subplots(6, len(shown), figsize=(4.6 * len(shown), 17), squeeze=False, layout="constrained")
        for d in range(6):
            for c, m in enumerate(shown):
                ax = axs[d][c]
                pcm = ax.pcolormesh(a2, a1, arr(s["diagonal"][m][d], (n1, n2)), shading="nearest", cmap="viridis", rasterized=True)
                fig.colorbar(pcm, ax=ax, label=f"{ENTRIES[d]} (N/m)")
                ax.set_title(f"{m}: {ENTRIES[d]}", fontsize=9)
                ax.set_xlabel(f"{names[1]} (deg)")
                ax.set_ylabel(f"{names[0]} (deg)")
        fig.suptitle(f"{s['name']}: diagonal stiffness over the sub-workspace (each panel its own colour scale; the offsets between models are in the relative-difference maps)")
        save(fig, out, f"{s['name']}_stiffness")
    for comp in comps:
        fe, an = comp.split(":")
        relative_difference_map(s, s["relative_difference"][comp], "(FE - analytic)/|analytic|",
                                f"relative difference {fe} vs {an}", f"reldiff_{fe}_vs_{an}", out)
    for pair, rel in s.get("fe_relative_difference", {}).items():
        a, b = pair.split(":")
        relative_difference_map(s, rel, f"({a} - {b})/|{b}|", f"relative difference {a} vs {b}",
                                f"fediff_{a}_vs_{b}", out)


def relative_difference_map(s, rel, what, title, name, out):
    """Six maps (one per diagonal entry) of a relative difference over a grid set, in %, each
    on a symmetric colour scale; nothing when no pose has a value."""
    if not any(v is not None for v in rel[0]):
        return
    n1, n2 = s["grid"]
    names = s["coordinate_names"]
    a1, a2 = np.array(s["axis1_deg"], float), np.array(s["axis2_deg"], float)
    fig, axs = plt.subplots(2, 3, figsize=(15, 8), squeeze=False, layout="constrained")
    for d in range(6):
        ax = axs[d // 3][d % 3]
        v = 100.0 * arr(rel[d], (n1, n2))
        m = np.nanmax(np.abs(v)) if np.isfinite(v).any() else 1.0
        m = m if m > 0 else 1.0
        pcm = ax.pcolormesh(a2, a1, v, shading="nearest", cmap="RdBu_r", vmin=-m, vmax=m, rasterized=True)
        fig.colorbar(pcm, ax=ax, label="%")
        ax.set_title(f"{ENTRIES[d]}: {what}", fontsize=9)
        ax.set_xlabel(f"{names[1]} (deg)")
        ax.set_ylabel(f"{names[0]} (deg)")
    fig.suptitle(f"{s['name']}: {title}")
    save(fig, out, f"{s['name']}_{name}")


def grid_panels(s, title, name, out, rows, panel):
    """rows x 6 panels over a grid set; panel(ax, row, entry) draws one and returns its mappable
    and colour-bar label."""
    names = s["coordinate_names"]
    fig, axs = plt.subplots(rows, 6, figsize=(24, 3.6 * rows + 0.6), squeeze=False, layout="constrained")
    for r in range(rows):
        for d in range(6):
            ax = axs[r][d]
            drawn = panel(ax, r, d)
            if drawn is not None:
                fig.colorbar(drawn[0], ax=ax, label=drawn[1])
            ax.set_xlabel(f"{names[1]} (deg)")
            ax.set_ylabel(f"{names[0]} (deg)")
    fig.suptitle(f"{s['name']}: {title}")
    save(fig, out, f"{s['name']}_{name}")


def sensitivity_figures(s, out):
    n1, n2 = s["grid"]
    a1, a2 = np.array(s["axis1_deg"], float), np.array(s["axis2_deg"], float)
    for model, sens in s.get("sensitivity", {}).items():
        inputs = sens["inputs"]
        el = [[arr(sens["elasticity"][d][k], (n1, n2)) for k in range(len(inputs))] for d in range(6)]
        # The dominant input, a categorical map: over every input (row 1), over the inputs the paper
        # takes unmeasured, the joint springs and the drive (row 2), and for a leg with bonded joint
        # solids over the joint solids' own inputs (row 3: their parts' E and nu, their dimensions).
        unmeasured = [k for k, sym in enumerate(inputs) if sym in ("Ksp", "Krp", "Ksm", "mu_c", "ds", "p")]
        joint_solid = list(range(sens.get("joint_inputs_from", len(inputs)), len(inputs)))

        def dominant(d, among):
            stack = np.stack([np.abs(el[d][k]) for k in among])
            best = np.nanargmax(np.where(np.isfinite(stack), stack, -1.0), axis=0).astype(float)
            # No input dominates where none moves the entry beyond rounding (|e| <= 1e-9).
            best[~np.isfinite(stack).any(axis=0) | (np.nanmax(np.where(np.isfinite(stack), stack, 0.0), axis=0) <= 1e-9)] = np.nan
            return np.vectorize(lambda b: among[int(b)] if np.isfinite(b) else np.nan)(best)

        # Over every input the report data has it already (batch/report_sensitivity.cpp).
        rows = [[arr(sens["dominant"][d], (n1, n2)) for d in range(6)]]
        row_titles = ["every input"]
        if unmeasured:
            rows.append([dominant(d, unmeasured) for d in range(6)])
            # With bonded joint solids Ksp and Krp do not enter: the row is the drive's.
            row_titles.append("the drive (Ksp, Krp do not enter)" if joint_solid else "joints and drive")
        if joint_solid:
            rows.append([dominant(d, joint_solid) for d in range(6)])
            row_titles.append("the joint solids' inputs")
        present = sorted({int(v) for row in rows for m in row for v in m[np.isfinite(m)].ravel()})
        if present:
            cmap = matplotlib.colormaps["tab20"].resampled(max(len(present), 2))
            code = {k: i for i, k in enumerate(present)}

            def dominant_panel(ax, r, d):
                v = np.vectorize(lambda x: code.get(int(x), np.nan) if np.isfinite(x) else np.nan)(rows[r][d])
                pcm = ax.pcolormesh(a2, a1, v, shading="nearest", cmap=cmap, vmin=-0.5, vmax=len(present) - 0.5,
                                    rasterized=True)
                skipped = sens.get("not_differentiated", [])
                what = ("every input" + (f" but {', '.join(skipped)} (not differentiated)" if skipped else "")
                        if r == 0 else row_titles[r])
                ax.set_title(f"{ENTRIES[d]}: dominant of {what}", fontsize=9)
                return None if d < 5 else (pcm, "input")

            grid_panels(s, f"{model}: the input with the largest |elasticity| of each diagonal entry "
                           f"(colours: {', '.join(f'{i}={inputs[k]}' for i, k in enumerate(present))})",
                        f"dominant_{model}", out, len(rows), dominant_panel)
        # The four inputs with the largest |elasticity| anywhere.
        peak = [max(np.nanmax(np.abs(el[d][k])) if np.isfinite(el[d][k]).any() else 0.0 for d in range(6))
                for k in range(len(inputs))]
        top = [k for k in np.argsort(peak)[::-1][:4] if peak[k] > 0]
        if top:
            def elasticity_panel(ax, r, d):
                v = el[d][top[r]]
                # Each panel on its own range: the elasticities vary little over a sub-workspace.
                pcm = ax.pcolormesh(a2, a1, v, shading="nearest", cmap="viridis", rasterized=True)
                lo, hi = (np.nanmin(v), np.nanmax(v)) if np.isfinite(v).any() else (np.nan, np.nan)
                ax.set_title(f"{ENTRIES[d]}: elasticity to {inputs[top[r]]} [{lo:.3g}, {hi:.3g}]", fontsize=9)
                return pcm, "(p/K) dK/dp"

            grid_panels(s, f"{model}: elasticities of kx..kw to the inputs that move them most", f"elasticity_{model}",
                        out, len(top), elasticity_panel)
        if "relative_sd" in sens:
            def band_panel(ax, _r, d):
                v = 100.0 * arr(sens["relative_sd"][d], (n1, n2))
                pcm = ax.pcolormesh(a2, a1, v, shading="nearest", cmap="viridis", rasterized=True)
                ax.set_title(f"{ENTRIES[d]}: first-order sd / K", fontsize=9)
                return pcm, "%"

            grid_panels(s, f"{model}: first-order band of kx..kw under the case's [sensitivity] spread "
                           f"({sens.get('spread', '')})", f"band_{model}", out, 1, band_panel)
            band_sections_figure(s, model, sens, out)
            band_surfaces_figure(s, model, sens, out)
        if "monte_carlo" in sens:
            mc = sens["monte_carlo"]

            mc_rows = [("sd_ratio", "Monte Carlo sd / first-order sd", "ratio"),
                       ("mean_shift", "(MC mean - K at the centres) / first-order sd", "sd")]

            def ratio_panel(ax, r, d):
                key, title, unit = mc_rows[r]
                v = arr(mc[key][d], (n1, n2))
                pcm = ax.pcolormesh(a2, a1, v, shading="nearest", cmap="viridis", rasterized=True)
                lo, hi = (np.nanmin(v), np.nanmax(v)) if np.isfinite(v).any() else (np.nan, np.nan)
                ax.set_title(f"{ENTRIES[d]}: {title} [{lo:.3g}, {hi:.3g}]", fontsize=8)
                return pcm, unit

            grid_panels(s, f"{model}: where the first order falls short: Monte Carlo ({mc['samples']} samples per "
                           f"pose, {mc['failed_samples']} failed over the set) against the first order, kx..kw "
                           f"(1 and 0 for an entry linear in the inputs over their spread)",
                        f"mc_ratio_{model}", out, len(mc_rows), ratio_panel)


def band_sections_figure(s, model, sens, out):
    """kx..kw along the grid's middle row and middle column: the entry at the spread's centres
    with its first-order band +/- 2 sd shaded (about 95 % for a normal response), beside the
    entry at the case's values (dashed; the band is not about it when the centres differ)."""
    if "centre" not in sens:
        return
    n1, n2 = s["grid"]
    names = s["coordinate_names"]
    a1, a2 = np.array(s["axis1_deg"], float), np.array(s["axis2_deg"], float)
    i1, i2 = n1 // 2, n2 // 2
    cuts = [(a2, lambda g: g[i1, :], f"{names[1]} (deg), {names[0]} = {a1[i1]:.3g} deg"),
            (a1, lambda g: g[:, i2], f"{names[0]} (deg), {names[1]} = {a2[i2]:.3g} deg")]
    fig, axs = plt.subplots(2, 6, figsize=(24, 7.8), squeeze=False, layout="constrained")
    for d in range(6):
        centre = arr(sens["centre"][d], (n1, n2))
        sd = arr(sens["relative_sd"][d], (n1, n2)) * np.abs(centre)
        case = arr(s["diagonal"][model][d], (n1, n2))
        for r, (x, cut, label) in enumerate(cuts):
            ax = axs[r][d]
            c, w = cut(centre), 2.0 * cut(sd)
            ax.fill_between(x, c - w, c + w, color="tab:blue", alpha=0.25, linewidth=0, label="centres +/- 2 sd")
            ax.plot(x, c, color="tab:blue", label="at the spread's centres")
            ax.plot(x, cut(case), color="black", linestyle="--", linewidth=1, label="at the case's values")
            if "monte_carlo" in sens:
                mc = sens["monte_carlo"]
                for q, label_q in (("p025", "Monte Carlo 2.5 and 97.5 %"), ("p975", None)):
                    ax.plot(x, cut(arr(mc[q][d], (n1, n2))), color="tab:orange", linestyle=":", linewidth=1.5,
                            label=label_q)
            ax.set_title(f"{ENTRIES[d]}", fontsize=9)
            ax.set_xlabel(label, fontsize=8)
            ax.set_ylabel(f"{ENTRIES[d]} (N/m)")
    axs[0][0].legend(fontsize=7)
    fig.suptitle(f"{s['name']}: {model}, kx..kw with the first-order band under the case's [sensitivity] spread "
                 f"({sens.get('spread', '')}), along the grid's middle row (top) and column (bottom)")
    save(fig, out, f"{s['name']}_band_sections_{model}")


def band_surfaces_figure(s, model, sens, out):
    """kx..kw over the two pose angles as surfaces, as the paper's Figs. 8 and 9 draw them: the
    entry at the spread's centres, and the first-order band +/- 2 sd as two translucent surfaces
    above and below it (with the Monte Carlo, its 2.5 and 97.5 percentiles as wireframes)."""
    if "centre" not in sens:
        return
    n1, n2 = s["grid"]
    names = s["coordinate_names"]
    a1, a2 = np.array(s["axis1_deg"], float), np.array(s["axis2_deg"], float)
    x, y = np.meshgrid(a2, a1)
    stride = max(1, max(n1, n2) // 24)
    fig = plt.figure(figsize=(21, 12), layout="constrained")
    mc = sens.get("monte_carlo")
    for d in range(6):
        ax = fig.add_subplot(2, 3, d + 1, projection="3d")
        centre = arr(sens["centre"][d], (n1, n2))
        sd = arr(sens["relative_sd"][d], (n1, n2)) * np.abs(centre)
        ax.plot_surface(x, y, centre, cmap="viridis", rstride=stride, cstride=stride, linewidth=0, alpha=0.9)
        for sign in (-2.0, 2.0):
            ax.plot_surface(x, y, centre + sign * sd, color="tab:blue", rstride=stride, cstride=stride, linewidth=0,
                            alpha=0.25)
        if mc is not None:
            for q in ("p025", "p975"):
                ax.plot_wireframe(x, y, arr(mc[q][d], (n1, n2)), color="tab:orange", rstride=2 * stride,
                                  cstride=2 * stride, linewidth=0.6)
        ax.set_title(f"{ENTRIES[d]}: at the centres, +/- 2 sd" + (" (orange: Monte Carlo 2.5, 97.5 %)" if mc else ""),
                     fontsize=9)
        ax.set_xlabel(f"{names[1]} (deg)", fontsize=8)
        ax.set_ylabel(f"{names[0]} (deg)", fontsize=8)
        ax.set_zlabel(f"{ENTRIES[d]} (N/m)", fontsize=8)
    fig.suptitle(f"{s['name']}: {model}, kx..kw over the grid with the first-order band under the case's "
                 f"[sensitivity] spread ({sens.get('spread', '')})")
    save(fig, out, f"{s['name']}_band_surfaces_{model}")


def extrapolation_figure(s, out):
    x = s.get("extrapolation")
    if x is None:
        return
    n1, n2 = s["grid"]
    a1, a2 = np.array(s["axis1_deg"], float), np.array(s["axis2_deg"], float)

    rows = [("order", "observed order p", 1.0, "p"),
            ("error", "estimated error of the finest mesh", 100.0, "%"),
            ("finest_change", "change between the two finest meshes", 100.0, "%")]

    def panel(ax, row, d):
        key, title, scale, unit = rows[row]
        values = arr(x[key][d], (n1, n2))
        ax.set_title(f"lambda{d + 1}: {title}")
        if np.all(np.isnan(values)):
            ax.text(0.5, 0.5, "at no pose", ha="center", va="center", transform=ax.transAxes)
            ax.set_xticks([])
            ax.set_yticks([])
            return None
        pcm = ax.pcolormesh(a2, a1, scale * values, shading="nearest", cmap="viridis", rasterized=True)
        return pcm, unit

    h = [1e3 * v for v in x["element_sizes_m"]]
    grid_panels(s, f"Richardson extrapolation of the reduced solid leg, h = {h[0]:.3g}, {h[1]:.3g}, {h[2]:.3g} mm "
                f"(blank: not monotone or outside the order band {x['order_band']})", "extrapolation", out, 3, panel)


def index_figures(s, models, out):
    fig, axs = plt.subplots(2, 3, figsize=(15, 8), squeeze=False, layout="constrained")
    for d in range(6):
        ax = axs[d // 3][d % 3]
        for m in models:
            v = arr(s["diagonal"][m][d])
            if np.isfinite(v).any():
                ax.plot(np.arange(len(v)), v, marker=".", label=m)
        ax.set_title(ENTRIES[d], fontsize=9)
        ax.set_xlabel("pose index")
        ax.set_ylabel("N/m")
    axs[0][0].legend(fontsize=7)
    fig.suptitle(f"{s['name']} ({s['kind']}): diagonal stiffness per pose")
    save(fig, out, f"{s['name']}_diagonal")


def pose_figure(c, out):
    mats = [(m, np.array(k, float)) for m, k in c["models"].items()]
    rels = [(comp, np.array(r["relative_difference"], float)) for comp, r in c["comparisons"].items()]
    panels = len(mats) + len(rels)
    if panels == 0:
        return
    fig, axs = plt.subplots(1, panels, figsize=(4.6 * panels, 4.4), squeeze=False, layout="constrained")
    for i, (m, k) in enumerate(mats):
        ax = axs[0][i]
        with np.errstate(divide="ignore"):
            im = ax.imshow(np.log10(np.abs(k) + 1e-300), cmap="magma", vmin=np.log10(np.abs(k).max()) - 8)
        fig.colorbar(im, ax=ax, label="log10 |K| (N/m)")
        ax.set_title(m, fontsize=9)
    for j, (comp, r) in enumerate(rels):
        ax = axs[0][len(mats) + j]
        m = max(np.abs(r).max(), 1e-16) * 100
        im = ax.imshow(100 * r, cmap="RdBu_r", vmin=-m, vmax=m)
        fig.colorbar(im, ax=ax, label="%")
        ax.set_title(f"relative difference {comp}", fontsize=9)
    for ax in axs[0]:
        ax.set_xticks(range(6), AXES)
        ax.set_yticks(range(6), AXES)
    q = c["q_display"]
    n = c["coordinate_names"]
    fig.suptitle(f"{c['set']} pose {c['index']}: {n[0]} = {q[0]:.4g} deg, {n[1]} = {q[1]:.4g} deg, {n[2]} = {q[2]:.5g} mm")
    save(fig, out, f"pose_{c['set']}_{c['index']}")


def convergence_figure(n, s, out):
    h = np.array([lv["element_size_m"] * 1e3 for lv in s["levels"]])
    eig = [q for q in s["quantities"] if q["name"].startswith("eigenvalue")]
    if not eig:
        return
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.4), layout="constrained")
    for q in eig:
        v = np.array(q["values"], float)
        order = q["order"]
        label = f"{q['name']} (p = {order:.2f})" if order is not None else f"{q['name']} (not monotone)"
        err = np.abs(v - q["extrapolated"]) / abs(q["extrapolated"])
        a1.loglog(h, np.where(err > 0, err, np.nan), "o-", label=label)
        a2.semilogx(h, v / q["beam_timoshenko"], "o-", label=q["name"])
    a1.set_xlabel("element size h (mm)")
    a1.set_ylabel("|f_h - f_Richardson| / |f_Richardson|")
    a1.legend(fontsize=7)
    a1.set_title("distance to the extrapolated value", fontsize=9)
    a2.axhline(1.0, color="k", lw=0.8, ls="--")
    a2.set_xlabel("element size h (mm)")
    a2.set_ylabel("f_h / f_beam (Timoshenko)")
    a2.legend(fontsize=7)
    a2.set_title("solid vs beam model", fontsize=9)
    for ax in (a1, a2):
        ax.invert_xaxis()
    fig.suptitle(f"mesh convergence {n}: {s['case']}, {s['element']}, ratio {s['ratio']}")
    save(fig, out, f"convergence_{n}")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        data = json.load(f)
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    for s in data["sets"]:
        if "grid" in s:
            grid_figures(s, data["models"], data["comparisons"], out)
            sensitivity_figures(s, out)
            extrapolation_figure(s, out)
        else:
            index_figures(s, data["models"], out)
    for c in data["chosen"]:
        pose_figure(c, out)
    for n, s in enumerate(data.get("mesh_convergence") or [], start=1):
        convergence_figure(n, s, out)
    with open(os.path.join(out, "versions.json"), "w") as f:
        json.dump({"python": sys.version.split()[0], "matplotlib": matplotlib.__version__, "numpy": np.__version__}, f)


if __name__ == "__main__":
    main()
