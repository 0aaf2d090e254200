#!/usr/bin/env bash
# The shared libraries murk's programs need at run time, and nothing else: the
# slim container image installs these. Idempotent (the test command runs it
# too, so what the image relies on is what CI checks).
set -euo pipefail

packages=(
  libgrpc++1.51 libprotobuf32        # the service
  libyaml-cpp0.7                     # scene and render files
  libopenimageio2.4                  # EXR and PNG
  libsqlite3-0                       # the volume catalogue
  libopencv-core406 libopencv-imgproc406 libopencv-imgcodecs406 libopencv-calib3d406 libopencv-video406  # murk-track
  ca-certificates
)

. "$(dirname "$0")/apt-packages.sh"
apt_install install-runtime-deps "${packages[@]}"
