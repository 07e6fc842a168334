# riserd in a container: built on Debian 12 with the packages of scripts/deps, run as a non-root
# user, listening on 0.0.0.0:8080. Beyond loopback riserd requires a token, so the container
# needs one in the environment:
#   docker build -f docker/Dockerfile -t riserd .
#   docker run -e RISER_TOKEN=$(openssl rand -hex 16) -p 8080:8080 -v riser-data:/var/lib/riser riserd
FROM debian:12 AS build
WORKDIR /src
COPY scripts/deps scripts/deps
RUN scripts/deps
COPY . .
RUN cmake --preset release -DRISER_BUILD_TESTS=OFF -DRISER_BUILD_BENCHMARKS=OFF \
 && cmake --build --preset release --target riserd riser riser_web

FROM debian:12-slim
# Runtime libraries of what riserd links: HDF5 (results and snapshots) and SQLite (the registry).
# Beast, Asio and nlohmann::json are header-only.
RUN apt-get update && apt-get install -y --no-install-recommends libhdf5-103-1 libsqlite3-0 \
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
