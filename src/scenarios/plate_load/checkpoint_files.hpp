#pragma once
/// The checkpoint files of a plate-load run: each rotated with the one it replaces (FILE.prev), so
/// that a run killed at any moment leaves one whole checkpoint to resume from.
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/checkpoint.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

/// The checkpoint that `file` replaced: `file`.prev.
std::filesystem::path previousOf(const std::filesystem::path& file);

/// Reads `file` if it exists and belongs to this configuration and phase. A damaged file (bad
/// checksum, truncated) is reported and treated as absent.
bool readMatchingCheckpoint(const std::filesystem::path& file, const std::string& fp,
                            const std::string& label, io::Checkpoint& out, std::FILE* progress);

/// The newest usable checkpoint of a phase: `file`, else the one it replaced (`file`.prev), with
/// a message saying which was used.
bool readResumable(const std::filesystem::path& file, const std::string& fp,
                   const std::string& label, io::Checkpoint& out, std::FILE* progress);

/// Writes a checkpoint and keeps the one it replaces as `file`.prev: killed at any moment, one of
/// the two is whole (each is renamed into place only once written; the checksum catches a file
/// damaged later), and readResumable falls back to the older one.
void writeRotatedCheckpoint(const std::filesystem::path& file, const io::Checkpoint& c);

/// Removes `file` and `file`.prev (those that exist).
void removeCheckpoint(const std::filesystem::path& file);

/// The settling phase's checkpoint: the world plus the layer measured before the plate was placed.
io::Checkpoint captureSettling(const PlateLoadSimulation& sim, const std::string& fp,
                               const LayerInfo& layer);

/// The layer stored in a checkpoint by captureSettling, or `fallback` if it holds none.
LayerInfo layerOf(const io::Checkpoint& c, LayerInfo fallback);

/// The state s at rest, as a world freshly built at its positions starts: zero velocities,
/// accelerations, angular velocities and angular accelerations, identity orientations, no contact
/// history, the first half-kick not yet done. Time, step count, persistent forces and blocked
/// dofs are kept.
world::WorldState atRest(world::WorldState s);

}  // namespace subgrade::scenarios
