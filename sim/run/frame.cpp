#include "sim/run/frame.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace riser {
namespace {

static_assert(std::endian::native == std::endian::little,
              "frames are little-endian and written from native memory");

struct SectionEntry {
  std::uint32_t kind, element, offset, count;
  float add, scale;
};
static_assert(sizeof(SectionEntry) == kFrameSectionEntryBytes);

std::size_t element_bytes(FrameElement element) {
  switch (element) {
    case FrameElement::f32:
      return 4;
    case FrameElement::u16:
      return 2;
    case FrameElement::u8:
      return 1;
    case FrameElement::f64:
      return 8;
  }
  return 0;
}

std::size_t aligned8(std::size_t bytes) {
  return (bytes + 7) / 8 * 8;
}

const std::vector<float>* cell_values(const Frame& frame, FrameSection section) {
  switch (section) {
    case FrameSection::porosity:
      return &frame.porosity;
    case FrameSection::gas_velocity:
      return &frame.gas_velocity;
    case FrameSection::pressure:
      return &frame.pressure;
    default:
      return nullptr;
  }
}

struct PlannedSection {
  SectionEntry entry;
  const void* data = nullptr;  // raw copy, or null for quantised values
  const std::vector<float>* quantise = nullptr;
};

// The quantised section: stored = round((value - min) / scale), scale = (max - min) / 65535.
PlannedSection quantised(FrameSection section, const std::vector<float>& values) {
  if (values.empty())
    return {{static_cast<std::uint32_t>(section), static_cast<std::uint32_t>(FrameElement::u16), 0,
             0, 0.0f, 1.0f},
            nullptr,
            &values};
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  const float add = *low;
  const float scale = *high > *low ? (*high - *low) / 65535.0f : 1.0f;
  return {{static_cast<std::uint32_t>(section), static_cast<std::uint32_t>(FrameElement::u16), 0,
           static_cast<std::uint32_t>(values.size()), add, scale},
          nullptr,
          &values};
}

PlannedSection raw(FrameSection section, FrameElement element, const void* data,
                   std::size_t count) {
  return {{static_cast<std::uint32_t>(section), static_cast<std::uint32_t>(element), 0,
           static_cast<std::uint32_t>(count), 0.0f, 1.0f},
          data,
          nullptr};
}

std::optional<PlannedSection> plan(const Frame& frame, FrameSection section, bool quantise) {
  switch (section) {
    case FrameSection::position:
      if (quantise) return quantised(section, frame.position);
      return raw(section, FrameElement::f32, frame.position.data(), frame.position.size());
    case FrameSection::species:
      return raw(section, FrameElement::u8, frame.species.data(), frame.species.size());
    case FrameSection::speed:
      if (quantise) return quantised(section, frame.speed);
      return raw(section, FrameElement::f32, frame.speed.data(), frame.speed.size());
    case FrameSection::vertical_velocity:
      if (quantise) return quantised(section, frame.vertical_velocity);
      return raw(section, FrameElement::f32, frame.vertical_velocity.data(),
                 frame.vertical_velocity.size());
    case FrameSection::scalars:
      if (frame.scalars.empty()) return std::nullopt;
      return raw(section, FrameElement::f64, frame.scalars.data(), frame.scalars.size());
    case FrameSection::matrices:
      if (frame.matrices.empty()) return std::nullopt;
      return raw(section, FrameElement::f64, frame.matrices.data(), frame.matrices.size());
    case FrameSection::porosity:
    case FrameSection::gas_velocity:
    case FrameSection::pressure: {
      const std::vector<float>& values = *cell_values(frame, section);
      if (values.empty()) return std::nullopt;
      if (quantise) return quantised(section, values);
      return raw(section, FrameElement::f32, values.data(), values.size());
    }
  }
  return std::nullopt;
}

template <typename T>
void put(std::string& bytes, std::size_t offset, const T& value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

template <typename T>
T get(std::string_view bytes, std::size_t offset) {
  if (offset + sizeof(T) > bytes.size()) throw std::invalid_argument("frame: truncated");
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

template <typename T>
std::vector<T> array_at(std::string_view bytes, const SectionEntry& entry) {
  std::vector<T> values(entry.count);
  if (entry.offset + entry.count * sizeof(T) > bytes.size())
    throw std::invalid_argument("frame: a section runs past the end");
  if (entry.count > 0)  // an empty vector's data() may be null, which memcpy may not be given
    std::memcpy(values.data(), bytes.data() + entry.offset, entry.count * sizeof(T));
  return values;
}

std::vector<float> floats_at(std::string_view bytes, const SectionEntry& entry) {
  if (entry.element == static_cast<std::uint32_t>(FrameElement::f32))
    return array_at<float>(bytes, entry);
  if (entry.element != static_cast<std::uint32_t>(FrameElement::u16))
    throw std::invalid_argument("frame: a section of floats is neither f32 nor u16");
  const std::vector<std::uint16_t> stored = array_at<std::uint16_t>(bytes, entry);
  std::vector<float> values(stored.size());
  for (std::size_t k = 0; k < stored.size(); ++k)
    values[k] = entry.add + entry.scale * static_cast<float>(stored[k]);
  return values;
}

}  // namespace

std::string_view section_name(FrameSection section) {
  switch (section) {
    case FrameSection::position:
      return "position";
    case FrameSection::species:
      return "species";
    case FrameSection::speed:
      return "speed";
    case FrameSection::porosity:
      return "porosity";
    case FrameSection::gas_velocity:
      return "gas_velocity";
    case FrameSection::pressure:
      return "pressure";
    case FrameSection::scalars:
      return "scalars";
    case FrameSection::matrices:
      return "matrices";
    case FrameSection::vertical_velocity:
      return "vertical_velocity";
  }
  return "unknown";
}

std::optional<FrameSection> section_named(std::string_view name) {
  for (const FrameSection section : kFrameSections)
    if (section_name(section) == name) return section;
  return std::nullopt;
}

Frame frame_of(const output::Snapshot& snapshot, std::span<const double> scalars,
               std::span<const double> matrices) {
  Frame frame;
  frame.step = snapshot.step;
  frame.time_s = snapshot.time_s;
  const output::ParticleData& p = snapshot.particles;
  const std::size_t n = p.x.size();
  frame.position.resize(2 * n);
  frame.speed.resize(n);
  frame.vertical_velocity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    frame.position[2 * i] = static_cast<float>(p.x[i]);
    frame.position[2 * i + 1] = static_cast<float>(p.y[i]);
    frame.speed[i] = static_cast<float>(std::hypot(p.vx[i], p.vy[i]));
    frame.vertical_velocity[i] = static_cast<float>(p.vy[i]);
  }
  frame.species = p.species;
  if (snapshot.grid) {
    frame.nx = snapshot.grid->nx;
    frame.ny = snapshot.grid->ny;
  }
  for (const output::CellFieldData& field : snapshot.fields) {
    std::vector<float>* target = field.name == "porosity"       ? &frame.porosity
                                 : field.name == "gas_velocity" ? &frame.gas_velocity
                                 : field.name == "pressure"     ? &frame.pressure
                                                                : nullptr;
    if (target != nullptr) target->assign(field.values.begin(), field.values.end());
  }
  frame.scalars.assign(scalars.begin(), scalars.end());
  frame.matrices.assign(matrices.begin(), matrices.end());
  return frame;
}

std::string FrameRequest::key() const {
  std::string text = quantise ? "u16:" : "f32:";
  for (const FrameSection section : sections)
    text += std::to_string(static_cast<std::uint32_t>(section)) + ",";
  return text;
}

std::string encode_frame(const Frame& frame, const FrameRequest& request) {
  std::vector<PlannedSection> planned;
  for (const FrameSection section : kFrameSections) {
    if (std::find(request.sections.begin(), request.sections.end(), section) ==
        request.sections.end())
      continue;
    if (auto one = plan(frame, section, request.quantise)) planned.push_back(*one);
  }
  std::size_t offset = aligned8(kFrameHeaderBytes + planned.size() * kFrameSectionEntryBytes);
  for (PlannedSection& section : planned) {
    section.entry.offset = static_cast<std::uint32_t>(offset);
    offset = aligned8(offset + section.entry.count *
                                   element_bytes(static_cast<FrameElement>(section.entry.element)));
  }
  std::string bytes(offset, '\0');
  std::memcpy(bytes.data(), "RSF1", 4);
  put(bytes, 4, static_cast<std::uint32_t>(planned.size()));
  put(bytes, 8, frame.sequence);
  put(bytes, 16, frame.step);
  put(bytes, 24, frame.time_s);
  put(bytes, 32, static_cast<std::uint32_t>(frame.particle_count()));
  put(bytes, 36, static_cast<std::uint32_t>(frame.nx));
  put(bytes, 40, static_cast<std::uint32_t>(frame.ny));
  for (std::size_t k = 0; k < planned.size(); ++k) {
    const PlannedSection& section = planned[k];
    put(bytes, kFrameHeaderBytes + k * kFrameSectionEntryBytes, section.entry);
    char* target = bytes.data() + section.entry.offset;
    if (section.quantise != nullptr) {
      for (const float value : *section.quantise) {
        const auto stored = static_cast<std::uint16_t>(
            std::lround((value - section.entry.add) / section.entry.scale));
        std::memcpy(target, &stored, sizeof stored);
        target += sizeof stored;
      }
    } else if (section.entry.count > 0) {
      std::memcpy(
          target, section.data,
          section.entry.count * element_bytes(static_cast<FrameElement>(section.entry.element)));
    }
  }
  return bytes;
}

Frame decode_frame(std::string_view bytes) {
  if (bytes.size() < kFrameHeaderBytes || bytes.substr(0, 4) != "RSF1")
    throw std::invalid_argument("frame: no RSF1 header");
  Frame frame;
  const auto sections = get<std::uint32_t>(bytes, 4);
  frame.sequence = get<std::uint64_t>(bytes, 8);
  frame.step = get<std::int64_t>(bytes, 16);
  frame.time_s = get<double>(bytes, 24);
  const auto particles = get<std::uint32_t>(bytes, 32);
  frame.nx = static_cast<std::int32_t>(get<std::uint32_t>(bytes, 36));
  frame.ny = static_cast<std::int32_t>(get<std::uint32_t>(bytes, 40));
  for (std::uint32_t k = 0; k < sections; ++k) {
    const auto entry = get<SectionEntry>(bytes, kFrameHeaderBytes + k * kFrameSectionEntryBytes);
    if (entry.offset % 8 != 0) throw std::invalid_argument("frame: a section is not 8-aligned");
    switch (static_cast<FrameSection>(entry.kind)) {
      case FrameSection::position:
        frame.position = floats_at(bytes, entry);
        break;
      case FrameSection::species:
        frame.species = array_at<std::uint8_t>(bytes, entry);
        break;
      case FrameSection::speed:
        frame.speed = floats_at(bytes, entry);
        break;
      case FrameSection::vertical_velocity:
        frame.vertical_velocity = floats_at(bytes, entry);
        break;
      case FrameSection::porosity:
        frame.porosity = floats_at(bytes, entry);
        break;
      case FrameSection::gas_velocity:
        frame.gas_velocity = floats_at(bytes, entry);
        break;
      case FrameSection::pressure:
        frame.pressure = floats_at(bytes, entry);
        break;
      case FrameSection::scalars:
        frame.scalars = array_at<double>(bytes, entry);
        break;
      case FrameSection::matrices:
        frame.matrices = array_at<double>(bytes, entry);
        break;
      default:
        throw std::invalid_argument("frame: unknown section kind " + std::to_string(entry.kind));
    }
  }
  if (!frame.species.empty() && frame.species.size() != particles)
    throw std::invalid_argument("frame: species count differs from the particle count");
  return frame;
}

}  // namespace riser
