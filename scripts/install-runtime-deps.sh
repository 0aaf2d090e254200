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

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-runtime-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-runtime-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
