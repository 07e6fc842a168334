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
constexpr std::uint32_t kLayoutVersion = 10;

std::vector<char> file_bytes(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw std::runtime_error("cannot open the checkpoint " + file.string());
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

CheckpointHead read_head(BinaryReader& in) {
  if (in.value<std::uint64_t>() != kMagic) throw std::runtime_error("it is not a riser checkpoint");
  if (in.value<std::uint32_t>() != kLayoutVersion)
    throw std::runtime_error("it was written by another version of riser");
  CheckpointHead head;
  in.text(head.case_json);
  head.changes_taken = static_cast<std::size_t>(in.value<std::uint64_t>());
  in.value(head.step);
  return head;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const CheckpointHead& head,
                      const CheckpointContents& contents) {
  output::publish_atomically(file, [&](const std::filesystem::path& part) {
    std::ofstream stream(part, std::ios::binary | std::ios::trunc);
    BinaryWriter out(stream);
    out.value(kMagic);
    out.value(kLayoutVersion);
    out.text(head.case_json);
    out.value(static_cast<std::uint64_t>(head.changes_taken));
    out.value(head.step);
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

CheckpointHead read_checkpoint_head(const std::filesystem::path& file) {
  const std::vector<char> raw = file_bytes(file);
  BinaryReader in(std::as_bytes(std::span(raw)));
  try {
    return read_head(in);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error("checkpoint " + file.string() + ": " + error.what());
  }
}

void read_checkpoint(const std::filesystem::path& file, const CheckpointContents& contents) {
  const std::vector<char> raw = file_bytes(file);
  BinaryReader in(std::as_bytes(std::span(raw)));
  try {
    read_head(in);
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
