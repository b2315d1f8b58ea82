#!/usr/bin/env bash
# The layer check must fail on each kind of crossing: a copy of the tree with one violation at a
# time, each of which check_layers.py must report (and the clean copy must pass).
# usage: check_layers_fails.sh SOURCE_DIR
set -euo pipefail
src=$1
check=$src/tests/layers/check_layers.py
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fresh() {
  rm -rf "$work/tree" && mkdir "$work/tree"
  (cd "$src" && cp -r --parents kernels render host "$work/tree/")
}
# shellcheck source=../expect_caught.sh
source "$src/tests/expect_caught.sh"
fresh
/usr/bin/python3 "$check" "$work/tree" > /dev/null || { echo "FAIL: the clean copy does not pass"; exit 1; }

fresh; echo '#include "host/elastic/moduli.hpp"' >> "$work/tree/host/dynamics/simulation.cpp"
expect_failure "dynamics including elastic" "host/dynamics/simulation.cpp"
fresh; echo '#include "host/state/system_state.hpp"' >> "$work/tree/render/picture.hpp"
expect_failure "render including a project type" "render/picture.hpp"
fresh; echo '#include "host/protocol/sample_run.hpp"' >> "$work/tree/host/io/run_file.cpp"
expect_failure "io including protocol (upwards)" "host/io/run_file.cpp"
fresh; echo '#include <cholmod.h>' >> "$work/tree/host/protocol/sample_run.cpp"
expect_failure "protocol including CHOLMOD" "must not depend on CHOLMOD"
fresh; echo 'target_link_libraries(cohdem_dynamics PRIVATE PkgConfig::FFTW3)' >> "$work/tree/host/dynamics/CMakeLists.txt"
expect_failure "dynamics linking FFTW" "must link without FFTW"
fresh; echo 'target_link_libraries(cohdem_io PRIVATE cohdem_analysis)' >> "$work/tree/host/io/CMakeLists.txt"
expect_failure "io linking analysis (protocol then links FFTW through it)" "cohdem_protocol links PkgConfig::FFTW3"
echo "every crossing caught"
