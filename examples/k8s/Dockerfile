# ov9d in a Debian 12 image, for render_single_job.yaml. UNTESTED HERE (no container registry
# or cluster was reachable); the build inside is the README's `make build`.
FROM debian:12
COPY . /opt/ov9d
WORKDIR /opt/ov9d
RUN apt-get update && apt-get install -y --no-install-recommends make && \
    make build && install -m 0755 build/ov9d /usr/local/bin/ov9d && \
    rm -rf build /var/lib/apt/lists/*
