// Checkpoint files: a search's state (every open box, also those in workers, and every
// solution so far) with a fingerprint of the system it belongs to, so that a search can be
// resumed after a crash, a kill or a stop. Bounds are hexadecimal floating point, exact.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "allgrasp/solver/BranchAndPrune.hpp"
#include "allgrasp/solver/LiftedSystem.hpp"

namespace allgrasp {

// A hash of the lifted system (its normal form as Minibex, its variables and rows) and of the
// solution width: a checkpoint only resumes the search it was written for.
std::string search_fingerprint(const LiftedSystem& system, double sigma);

// The checkpoint as JSON, with a "checksum" of its other members.
nlohmann::json checkpoint_json(const SearchState& state, const std::string& fingerprint,
                               std::size_t box_size);
// Throws InputError naming `file` (and the field) when the JSON is malformed, does not fit
// box_size, or has another fingerprint. The checksum is read_checkpoint's to check.
SearchState checkpoint_from_json(const nlohmann::json& json, const std::string& fingerprint,
                                 std::size_t box_size, const std::string& file);

// Writes the checkpoint atomically: a temporary file in the same folder, flushed to disk,
// then renamed over `path` (a reader sees the old file or the new one, never a part).
void write_checkpoint(const std::string& path, const SearchState& state,
                      const std::string& fingerprint, std::size_t box_size);
// Refuses (InputError naming `path`) a file that is not JSON or whose checksum does not match
// its content (damaged, or edited), then reads it with checkpoint_from_json.
SearchState read_checkpoint(const std::string& path, const std::string& fingerprint,
                            std::size_t box_size);

}  // namespace allgrasp
