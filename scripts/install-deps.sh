#!/usr/bin/env bash
# Installs every Debian package murk needs to build and test. Idempotent: packages
# already present are skipped, so the CI, the README command and the Dockerfile all call it.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev        # dense linear algebra (phase matrices, SH projection)
  libyaml-cpp-dev      # scene files (core/scene only)
  libgtest-dev libgmock-dev  # unit tests
  libbenchmark-dev     # bench/
  libopenimageio-dev   # EXR and PNG output (core/image only)
  zlib1g-dev           # PNG frames deflated directly (core/image)
  libopencv-dev        # the client's tracker; in tests only the camera model's check against cv::undistortPoints
  libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc  # the service (proto/, server/, client/)
  libsqlite3-dev       # the server's volume catalogue
  libssl-dev openssl   # TLS: test certificates for the server
  nlohmann-json3-dev   # ground-truth and report JSON (client/)
  clang-14 libclang-rt-14-dev  # libFuzzer for the request-conversion fuzz target
  python3-matplotlib   # bench/tradeoff_plot.py: the error-against-time plot of docs/tradeoff.md; client/python/examples/plot_ed.py
  python3-grpcio python3-protobuf python3-numpy  # the Python client, murk_client (client/python, docs/python.md)
  python3-opencv python3-yaml  # murk_client's examples and tests
)

. "$(dirname "$0")/apt-packages.sh"
apt_install install-deps "${packages[@]}"
