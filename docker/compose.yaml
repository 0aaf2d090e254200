# Two server replicas, a campaign spread across them, and the test suite.
#   docker compose -f docker/compose.yaml up --build --exit-code-from evaluation evaluation
#   docker compose -f docker/compose.yaml run --rm ci
name: murk

x-server: &server
  build: {context: .., dockerfile: docker/Dockerfile, target: runtime}
  image: murk:latest
  restart: unless-stopped
  # The image's HEALTHCHECK (murk-health over the gRPC health protocol) applies.

services:
  server-a:
    <<: *server
    volumes: [store-a:/data]
  server-b:
    <<: *server
    volumes: [store-b:/data]

  # Runs the example campaign against both replicas (round robin, one sequence
  # per server at a time) and exits non-zero when detection falls below 0.6.
  evaluation:
    image: murk:latest
    depends_on:
      server-a: {condition: service_healthy}
      server-b: {condition: service_healthy}
    entrypoint: ["murk-track"]
    command: ["campaign", "/opt/murk/share/murk/scenes/campaigns/example.yaml",
              "--server", "server-a:50051", "--server", "server-b:50051",
              "--min-detection-rate", "0.6", "-o", "/reports/example"]
    volumes: [reports:/reports]

  # The test command inside the build image.
  ci:
    build: {context: .., dockerfile: docker/Dockerfile, target: ci}
    profiles: [ci]

volumes:
  store-a: {}
  store-b: {}
  reports: {}
