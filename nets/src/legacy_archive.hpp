// Reading the libtorch model archives FeudalNav wrote before its weight files
// (weight_file.hpp), once, to convert them (`feudalnav convert-model`). The
// archive's code entries are never read or compiled: its pickle is unpickled
// with every class standing in as an empty record, and only the tensors and
// the feudalnav.* settings in the objects' state are kept. Meant for one's own
// old model files; every other command reads weight files only.
// Private to nets/src: libtorch headers stay out of the rest of the project.
#pragma once

#include <string>

#include "weight_file.hpp"

namespace fn::nets {

/// The tensors (named as the module's parameters and buffers) and the
/// network's spec (meta, as Net::save writes it) of a legacy archive. Throws
/// std::runtime_error naming `path` and what is wrong.
WeightFile read_legacy_archive(const std::string& path);

}  // namespace fn::nets
