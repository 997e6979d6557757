// Rotated checkpoints: write, read back (falling back to the previous one), remove.
#include "scenarios/plate_load/checkpoint_files.hpp"

#include <system_error>
#include <utility>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios {

fs::path previousOf(const fs::path& file) {
  fs::path p = file;
  p += ".prev";
  return p;
}

bool readMatchingCheckpoint(const fs::path& file, const std::string& fp, const std::string& label,
                            io::Checkpoint& out, std::FILE* progress) {
  if (!fs::exists(file)) return false;
  io::Checkpoint c;
  try {
    c = io::readCheckpoint(file);
  } catch (const InputError& e) {
    if (progress) {
      std::string why;
      for (const auto& p : e.problems()) why += (why.empty() ? "" : "; ") + p;
      std::fprintf(progress, "plate-load: %s is damaged and not used (%s)\n", file.c_str(),
                   why.c_str());
    }
    return false;
  }
  if (c.config_fingerprint != fp || c.label != label) {
    if (progress)
      std::fprintf(progress, "plate-load: %s belongs to another configuration; not reused\n",
                   file.c_str());
    return false;
  }
  out = std::move(c);
  return true;
}

bool readResumable(const fs::path& file, const std::string& fp, const std::string& label,
                   io::Checkpoint& out, std::FILE* progress) {
  if (readMatchingCheckpoint(file, fp, label, out, progress)) return true;
  const fs::path prev = previousOf(file);
  if (!readMatchingCheckpoint(prev, fp, label, out, progress)) return false;
  if (progress)
    std::fprintf(progress,
                 "plate-load: using the previous checkpoint %s (t = %.6g s) instead of %s\n",
                 prev.c_str(), out.world.time, file.c_str());
  return true;
}

void writeRotatedCheckpoint(const fs::path& file, const io::Checkpoint& c) {
  std::error_code ec;
  if (fs::exists(file)) {
    fs::rename(file, previousOf(file), ec);
    if (ec)
      throw IoError("cannot rename " + file.string() + " to " + previousOf(file).string() + ": " +
                    ec.message());
  }
  io::writeCheckpoint(file, c);
}

void removeCheckpoint(const fs::path& file) {
  std::error_code ec;
  fs::remove(file, ec);
  fs::remove(previousOf(file), ec);
}

io::Checkpoint captureSettling(const PlateLoadSimulation& sim, const std::string& fp,
                               const LayerInfo& layer) {
  io::Checkpoint c = sim.capture("settling", fp);
  c.scalars.emplace_back("layer_particles", layer.particles);
  c.scalars.emplace_back("layer_thickness", layer.thickness);
  c.scalars.emplace_back("layer_porosity", layer.porosity);
  c.scalars.emplace_back("layer_coordination", layer.coordination);
  return c;
}

LayerInfo layerOf(const io::Checkpoint& c, LayerInfo fallback) {
  const auto n = io::findScalar(c, "layer_particles"), t = io::findScalar(c, "layer_thickness"),
             p = io::findScalar(c, "layer_porosity");
  if (!n || !t || !p) return fallback;
  fallback.particles = static_cast<int>(*n);
  fallback.thickness = *t;
  fallback.porosity = *p;
  if (const auto z = io::findScalar(c, "layer_coordination")) fallback.coordination = *z;
  return fallback;
}

world::WorldState atRest(world::WorldState s) {
  for (world::BodyState& b : s.bodies) {
    b.orientation = Quat::Identity();
    b.velocity_half = Vec3::Zero();
    b.acceleration = Vec3::Zero();
    b.angular_velocity_half = Vec3::Zero();
    b.angular_acceleration = Vec3::Zero();
  }
  s.pairs.clear();
  s.started = false;
  return s;
}

}  // namespace subgrade::scenarios
