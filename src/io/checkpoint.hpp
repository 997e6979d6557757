#pragma once
/// Checkpoints: the complete dynamic state of a run at one instant, in a versioned binary file,
/// restored bitwise (every double is copied byte for byte, NaN payloads and -0.0 included), so a
/// run resumed from a checkpoint continues exactly as the uninterrupted run.
///
/// File layout, version 2 (all integers and doubles little-endian; the header records the byte
/// order and the sizes the reader checks):
///   header, 40 bytes:
///     "SUBGRADE-CKPT" (13 bytes), u8 0 (NUL), u16 format version,
///     u32 byte-order mark 0x01020304, u8 sizeof(double) = 8, u8 sizeof(BodyId) = 4,
///     u8 doubles per BurgersState = 3, u8 0 (reserved),
///     u64 payload length [bytes], u64 FNV-1a 64-bit hash of the payload.
///   payload: sections in this order, each "4-character tag, u64 length, content":
///     META  label and config_fingerprint, each as u64 length + bytes
///     TIME  time, steps (i64), started (u8), dt
///     BODY  u64 count, then per body: kind (u8), radius, position (3), orientation (w, x, y, z),
///           velocity_half, acceleration, angular_velocity_half, angular_acceleration,
///           persistent_force, dof_linear, dof_angular (3 doubles each): 233 bytes
///     PAIR  u64 count, then per pair: a, b (i32), tangential_force (3), rolling_moment (3),
///           twisting_moment, normal (3): 88 bytes
///     SUPP  u64 count, then per supported body: reference (3), then per axis x, y, z: s, z, u_prev
///     SCAL  u64 count, then per value: name (u64 length + bytes), value
///     ARRY  u64 count, then per array: name (u64 length + bytes), u64 length, the doubles
/// Version 1 files (no ARRY section; the per-tile release hold stored as the scalars
/// "release_hold_0" .. "release_hold_{n-1}") are still read: those scalars become the array
/// "release_hold" (kReleaseHoldArray), so older checkpoints resume.
/// Reading checks everything before it allocates: the magic, the version, the byte order and sizes,
/// the file length against the header, the checksum, then every length against what is left.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "rheology/burgers.hpp"
#include "world/world_state.hpp"

namespace subgrade::io {

/// Format version this build writes; it also reads version 1.
inline constexpr int kCheckpointVersion = 2;

/// The array that version 1's scalars "release_hold_K" are read into: each tile's holding force
/// at t_ref [N].
inline constexpr std::string_view kReleaseHoldArray = "release_hold";

/// Everything a scenario needs to resume: the world, the supports and named scenario values.
struct Checkpoint {
  std::string label;                    ///< phase name, e.g. "settled", "fixed", "viscoelastic"
  std::string config_fingerprint;       ///< identifies the configuration; checked by the caller
  world::WorldState world;              ///< bodies, pair histories, clock
  std::vector<Vec3> support_reference;  ///< reference position per supported body [m]
  std::vector<std::array<rheology::BurgersState, 3>>
      support_states;  ///< per supported body, per axis x, y, z [m]
  std::vector<std::pair<std::string, double>> scalars;  ///< named scenario values [SI unit of each]
  /// named scenario arrays, e.g. one value per tile [SI unit of each]
  std::vector<std::pair<std::string, std::vector<double>>> arrays;
};

/// Writes atomically (temporary file renamed on success, nothing left on failure). Throws
/// InputError (nothing written) if support_reference and support_states differ in size or a
/// scalar or array name is empty or repeated; IoError if the file cannot be written.
void writeCheckpoint(const std::filesystem::path& file, const Checkpoint& c);

/// Reads a checkpoint written by writeCheckpoint (this version or version 1). Throws IoError naming
/// the path if it cannot be opened or read; InputError naming the path and the problem for a file
/// that is not a checkpoint, has another version or byte order, is truncated ("truncated at byte
/// N"), is damaged
/// ("checksum mismatch"), or holds lengths larger than what is left of the file.
Checkpoint readCheckpoint(const std::filesystem::path& file);

/// The value of the named scalar, or nothing if the checkpoint has none of that name.
std::optional<double> findScalar(const Checkpoint& c, std::string_view name);

/// The named array, or nullptr if the checkpoint has none of that name (points into c).
const std::vector<double>* findArray(const Checkpoint& c, std::string_view name);

/// The checkpoint's scalars by name, for looking up many of them (a tile's release hold each):
/// findScalar is a linear search. Refers to the checkpoint's names: it must outlive the table.
/// A name repeated in the file gives its first value, as findScalar does.
class ScalarTable {
 public:
  explicit ScalarTable(const Checkpoint& c);
  std::optional<double> find(std::string_view name) const;  ///< nothing if no scalar has the name

 private:
  std::unordered_map<std::string_view, double> m_values;
};

}  // namespace subgrade::io
