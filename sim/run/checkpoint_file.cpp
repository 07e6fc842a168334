#include "sim/run/checkpoint_file.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "sim/core/binary_archive.hpp"
#include "sim/diagnostics/diagnostics.hpp"
#include "sim/output/atomic_file.hpp"
#include "sim/output/output_error.hpp"
#include "sim/simulation.hpp"

namespace riser {
namespace {

constexpr std::uint64_t kMagic = 0x31544e5043534952ULL;  // "RISCPNT1"
constexpr std::uint32_t kLayoutVersion = 9;

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const std::string& case_json,
                      const CheckpointContents& contents) {
  output::publish_atomically(file, [&](const std::filesystem::path& part) {
    std::ofstream stream(part, std::ios::binary | std::ios::trunc);
    BinaryWriter out(stream);
    out.value(kMagic);
    out.value(kLayoutVersion);
    out.text(case_json);
    contents.simulation.save(out);
    contents.diagnostics.save(out);
    out.value(static_cast<std::uint64_t>(contents.snapshots.size()));
    for (const output::SnapshotEntry& entry : contents.snapshots) {
      out.text(entry.file.generic_string());
      out.value(entry.time_s);
      out.value(entry.step);
      out.value(static_cast<std::uint64_t>(entry.particle_count));
    }
    out.value(contents.wall_s);
    stream.flush();
    if (!stream) throw output::OutputError(part, "", "cannot write the checkpoint");
  });
}

void read_checkpoint(const std::filesystem::path& file, const std::string& case_json,
                     const CheckpointContents& contents) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw std::runtime_error("cannot open the checkpoint " + file.string());
  const std::vector<char> raw((std::istreambuf_iterator<char>(stream)),
                              std::istreambuf_iterator<char>());
  BinaryReader in(std::as_bytes(std::span(raw)));
  try {
    if (in.value<std::uint64_t>() != kMagic)
      throw std::runtime_error("it is not a riser checkpoint");
    if (in.value<std::uint32_t>() != kLayoutVersion)
      throw std::runtime_error("it was written by another version of riser");
    std::string saved_case;
    in.text(saved_case);
    if (saved_case != case_json)
      throw std::runtime_error("it belongs to another case (the resolved cases differ)");
    contents.simulation.restore(in);
    contents.diagnostics.restore(in);
    contents.snapshots.resize(static_cast<std::size_t>(in.value<std::uint64_t>()));
    for (output::SnapshotEntry& entry : contents.snapshots) {
      std::string name;
      in.text(name);
      entry.file = name;
      in.value(entry.time_s);
      in.value(entry.step);
      entry.particle_count = static_cast<std::size_t>(in.value<std::uint64_t>());
    }
    in.value(contents.wall_s);
    if (!in.at_end()) throw std::runtime_error("it has bytes past its end");
  } catch (const std::runtime_error& error) {
    throw std::runtime_error("checkpoint " + file.string() + ": " + error.what());
  }
}

}  // namespace riser
