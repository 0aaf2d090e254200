# murk in containers. Every step calls the project's own scripts, the same ones
# the CI runs (scripts/test.sh calls install-deps.sh, install-runtime-deps.sh
# and build.sh), so what CI proves holds inside the image.
#
#   docker build -f docker/Dockerfile -t murk .            # the slim server image
#   docker build -f docker/Dockerfile --target ci -t murk-ci . && docker run murk-ci

# Build: every -dev package, the Release build, installed into /opt/murk.
FROM debian:bookworm AS build
WORKDIR /src
COPY scripts/install-deps.sh scripts/install-runtime-deps.sh scripts/apt-packages.sh scripts/
RUN bash scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN bash scripts/build.sh build/release --install /opt/murk

# CI: the test command inside the container.
FROM build AS ci
CMD ["bash", "scripts/test.sh"]

# Runtime: only the shared libraries, a non-root user, the server as entry point.
FROM debian:bookworm-slim AS runtime
COPY scripts/install-runtime-deps.sh scripts/apt-packages.sh /tmp/scripts/
RUN bash /tmp/scripts/install-runtime-deps.sh && rm -rf /var/lib/apt/lists/* /tmp/scripts \
    && useradd --system --create-home --home-dir /home/murk murk \
    && mkdir -p /data && chown murk /data
COPY --from=build /opt/murk /opt/murk
ENV PATH=/opt/murk/bin:$PATH
USER murk
VOLUME /data
EXPOSE 50051
HEALTHCHECK --interval=10s --timeout=5s --start-period=5s --retries=3 CMD ["murk-health", "127.0.0.1:50051"]
ENTRYPOINT ["murk-server", "--address", "0.0.0.0:50051", "--data-dir", "/data"]
