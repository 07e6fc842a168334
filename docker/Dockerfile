# Builds riser on Debian 12 with the same packages as scripts/deps and runs the `riser` tool as a
# non-root user. The daemon issue turns the runtime stage into riserd listening on 0.0.0.0.
FROM debian:12 AS build
WORKDIR /src
COPY scripts/deps scripts/deps
RUN scripts/deps
COPY . .
RUN cmake --preset release -DRISER_BUILD_TESTS=OFF -DRISER_BUILD_BENCHMARKS=OFF \
 && cmake --build --preset release --target riser

FROM debian:12-slim
# The HDF5 runtime that libhdf5-dev links against (snapshots and results are HDF5).
RUN apt-get update && apt-get install -y --no-install-recommends libhdf5-103-1 \
 && rm -rf /var/lib/apt/lists/* && useradd --system --create-home riser
COPY --from=build /src/build/release/sim/riser /usr/local/bin/riser
COPY --from=build /src/configs /opt/riser/configs
USER riser
WORKDIR /home/riser
ENTRYPOINT ["riser"]
CMD ["presets"]
