// Caches that several processes may build at once (two trainings on one
// demonstration set): each writer fills a temporary file of its own and renames
// it over the cache, so a reader sees a whole cache or none, and two writers of
// the same cache never rename each other's half-written file.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace fn::learning {

/// A temporary name beside `file` that no other process or thread uses:
/// FILE.tmp.PID.N.
std::string private_tmp_name(const std::string& file);

/// Writes `file` whole or not at all: `fill` writes into a private temporary
/// file, which is renamed over `file` only if every write succeeded; otherwise
/// the temporary file is removed and the error names it (disk full, say).
/// Temporaries of `file` left by writers that died (their process is gone) are
/// removed first, so a killed training leaves no litter past the next one.
void write_cache_file(const std::string& file, const std::function<void(std::ostream&)>& fill);

}  // namespace fn::learning
