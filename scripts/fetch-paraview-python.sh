#!/usr/bin/env bash
# ParaView 5.11 with its Python beside the build, for the ParaView check of pkmfem's VTK
# output (tests/integration/paraview_check.sh) and postproc/paraview/*.py.
#
# Debian's python3-paraview cannot be installed together with python3-vtk9 (which
# libvtk9-dev needs): both ship the `vtkmodules` package. So this installs Debian's
# `paraview` (the GUI and its libraries, with apt-get) and only *extracts* the matching
# python3-paraview .deb (dpkg -x, not installed) into DIR; a wrapper DIR/pvpython-pkmfem
# runs its pvpython (on $DISPLAY, or on its own Xvfb when unset) with PKMFEM_PARAVIEW_SITE set, so that the
# scripts put ParaView's vtkmodules before python3-vtk9's.
#
#   bash scripts/fetch-paraview-python.sh [DIR]    (default /opt/pkmfem/paraview-python)
# Idempotent: a second run only checks. Needs root for apt-get (not when already present).
set -euo pipefail
dir=${1:-${PKMFEM_PARAVIEW_DIR:-/opt/pkmfem/paraview-python}}
wrapper="$dir/pvpython-pkmfem"

for p in paraview xvfb; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    if [ "$(id -u)" -ne 0 ]; then
      echo "fetch-paraview-python: package $p missing and not root" >&2
      exit 1
    fi
    echo "fetch-paraview-python: installing $p"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$p" ||
      { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$p"; }
  fi
done
version=$(dpkg-query -W -f='${Version}' paraview)
# The stamp covers this script too: a changed wrapper template is rewritten.
stamp="$version $(sha256sum "$0" | cut -c1-16)"

if [ -x "$wrapper" ] && [ "$(cat "$dir/version" 2>/dev/null)" = "$stamp" ]; then
  echo "fetch-paraview-python: $wrapper (paraview $version) present"
  exit 0
fi

mkdir -p "$dir"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && apt-get download "python3-paraview=$version" >/dev/null 2>&1) ||
  { apt-get update -qq && (cd "$tmp" && apt-get download "python3-paraview=$version"); }
rm -rf "$dir/root"
dpkg -x "$tmp"/python3-paraview_*.deb "$dir/root"
site="$dir/root/usr/lib/python3/dist-packages"
[ -d "$site/paraview" ] || { echo "fetch-paraview-python: no paraview module in the .deb" >&2; exit 1; }
cat >"$wrapper" <<EOF
#!/usr/bin/env bash
# pvpython of Debian's python3-paraview $version, extracted by scripts/fetch-paraview-python.sh.
# Renders on \$DISPLAY when set, else on its own Xvfb, which picks a free display itself
# (-displayfd: no race between concurrent runs, unlike xvfb-run -a) and never resets
# (-noreset: by default an X server resets when its last client disconnects, and ParaView,
# which probes the display with one connection before opening its own, then fails with
# "bad X server connection" whenever the machine is busy).
export PKMFEM_PARAVIEW_SITE="$site"
if [ -z "\${DISPLAY:-}" ]; then
  fd_file=\$(mktemp)
  Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"\$fd_file" 2>/dev/null &
  xvfb_pid=\$!
  # On exit, wait for Xvfb to be gone: a server still shutting down keeps its display's
  # abstract socket, and the next run's client would connect to it and fail.
  trap 'kill \$xvfb_pid 2>/dev/null; wait \$xvfb_pid 2>/dev/null; rm -f "\$fd_file"' EXIT
  for _ in \$(seq 200); do [ -s "\$fd_file" ] && break; sleep 0.05; done
  [ -s "\$fd_file" ] || { echo "pvpython-pkmfem: Xvfb did not start" >&2; exit 1; }
  export DISPLAY=":\$(head -n1 "\$fd_file")"
fi
"$dir/root/usr/bin/pvpython" "\$@"
EOF
chmod +x "$wrapper"
echo "$stamp" >"$dir/version"
echo "fetch-paraview-python: $wrapper (paraview $version)"
