#pragma once
// A registrar checkpoint on disk: header (magic, format, payload size, checksum) and payload.
// Written atomically: to FILE.tmp, fsync, rename over FILE, fsync of the directory, so that a
// crash at any moment leaves the previous checkpoint or the new one, never a torn file.

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "radreg/core/checkpoint.hpp"

namespace radreg::registrar {

class CheckpointFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws CheckpointFileError (with the path and the system's reason) when it cannot write.
void write_checkpoint_file(const std::string& path, const std::string& payload);

// The payload, or nothing when there is no file. Throws CheckpointFileError when the file is
// there but is not a whole checkpoint of this format: not one at all, another format version,
// truncated, or altered (checksum).
std::optional<std::string> read_checkpoint_file(const std::string& path);

// Renames a refused checkpoint to PATH.refused-<UTC time> so that it is kept for a look and
// the next start is clean; returns the new name. Throws CheckpointFileError.
std::string move_checkpoint_aside(const std::string& path);

// At a start: the checkpoint at `path` read and given to `restore` (which throws
// core::CheckpointError for a state it cannot take; true). No file yet: logged, false. A file
// refused, unreadable or not restorable: logged with the reason, moved aside, `clean` undoes
// whatever `restore` began, false: a fresh start, never a mix of two states.
bool restore_checkpoint_file(const std::string& path, double period_s,
                             const std::function<void(core::CheckpointReader&)>& restore,
                             const std::function<void()>& clean);

}  // namespace radreg::registrar
