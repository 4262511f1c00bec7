# mpcg in containers: a build stage that compiles the project, then a slim
# runtime image with the executables and the DDS runtime libraries only.
#
#   docker build -t mpcg -f docker/Dockerfile .          # from the repository root
#
# BASE_IMAGE is any Debian 12 (bookworm) image; the default is the official
# one. tests/docker/run-compose-test.sh passes a locally debootstrapped image.
ARG BASE_IMAGE=debian:bookworm

# ---------------------------------------------------------------- build
FROM ${BASE_IMAGE} AS build
ARG JOBS=2
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
# The dependencies first, in a layer of their own (cached across source edits).
COPY scripts/install-deps.sh scripts/install-deps.sh
# No mpcg view in the images: it needs npm to build and a browser to test.
RUN MPCG_VIEW_DEPS=OFF ./scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release \
          -DMPCG_BUILD_TESTS=OFF -DMPCG_BUILD_BENCHMARKS=OFF -DMPCG_BUILD_VIEW=OFF \
 && cmake --build /build -j"${JOBS}" \
 && strip /build/bin/*

# ---------------------------------------------------------------- runtime
FROM ${BASE_IMAGE} AS runtime
ENV DEBIAN_FRONTEND=noninteractive
# Shared libraries only: Ipopt, Cyclone DDS (libddsc0debian), Fast DDS and
# Fast CDR, yaml-cpp, spdlog (and, through their dependencies, fmt, BLAS,
# MUMPS, tinyxml2, iceoryx, OpenSSL).
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      coinor-libipopt1v5 libddsc0debian libfastrtps2.9 libfastcdr1 \
      libyaml-cpp0.7 libspdlog1.10 \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /build/bin/ /usr/local/bin/
COPY docker/cyclonedds.xml docker/fastdds.xml docker/scenario.yaml /etc/mpcg/
# Only read when MPCG_DDS_NETWORK=default (the vendors' own configuration);
# the default network, loopback, builds the same set-up in code.
ENV CYCLONEDDS_URI=file:///etc/mpcg/cyclonedds.xml \
    FASTRTPS_DEFAULT_PROFILES_FILE=/etc/mpcg/fastdds.xml
WORKDIR /out
CMD ["mpcg", "--help"]
