# riserd in a container: built on Debian 12 with what scripts/deps --build installs, run as a
# non-root user, listening on 0.0.0.0:8080. Beyond loopback riserd requires a token, so the
# container needs one in the environment:
#   docker build -f docker/Dockerfile -t riserd .
#   docker run -e RISER_TOKEN=$(openssl rand -hex 16) -p 8080:8080 -v riser-data:/var/lib/riser riserd
# Where no image registry is reachable, make the base from Debian's archive and build on it with
# podman (what tests/container/container_test.sh does; docker/README.md has the details):
#   docker/base_image.sh
#   podman --runtime runc build --pull=never --network=host --ulimit nofile=4096:4096 \
#     --secret id=ca_bundle,src=/etc/ssl/certs/ca-certificates.crt \
#     --build-arg BASE=localhost/riser-base:bookworm -f docker/Dockerfile -t riserd .
ARG BASE=debian:12
FROM ${BASE} AS build
WORKDIR /src
COPY scripts/deps scripts/deps
RUN scripts/deps --build
COPY . .
# npm fetches the viewer's libraries over TLS. Where the network intercepts TLS, give the build
# the CA bundle that trusts it as the secret ca_bundle (--secret id=ca_bundle,src=FILE); without
# it, Node's own roots are used.
RUN --mount=type=secret,id=ca_bundle \
    if [ -s /run/secrets/ca_bundle ]; then export NODE_EXTRA_CA_CERTS=/run/secrets/ca_bundle; fi \
 && cmake --preset release -DRISER_BUILD_TESTS=OFF -DRISER_BUILD_BENCHMARKS=OFF \
 && cmake --build --preset release --target riserd riser riser_web

FROM ${BASE}
# Runtime libraries of what riserd links: HDF5 (results and snapshots), SQLite (the registry)
# and GCC's OpenMP runtime (a run's threads). Beast, Asio and nlohmann::json are header-only.
RUN apt-get update && apt-get install -y --no-install-recommends libhdf5-103-1 libsqlite3-0 libgomp1 \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --create-home riser \
 && mkdir -p /var/lib/riser && chown riser /var/lib/riser
COPY --from=build /src/build/release/server/riserd /usr/local/bin/riserd
COPY --from=build /src/build/release/sim/riser /usr/local/bin/riser
COPY --from=build /src/configs /opt/riser/configs
COPY --from=build /src/build/release/viewer /opt/riser/web
USER riser
WORKDIR /home/riser
VOLUME /var/lib/riser
EXPOSE 8080
STOPSIGNAL SIGTERM
ENTRYPOINT ["riserd", "--listen", "0.0.0.0:8080", "--data", "/var/lib/riser", "--web", "/opt/riser/web"]
