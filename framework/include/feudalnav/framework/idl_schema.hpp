// The OMG IDL text of the project's message types, for readers outside the
// project: MCAP files (schema encoding `omgidl`) and Foxglove clients decode
// messages with it. One text serves every type: the IDL files of the project
// concatenated, framework.idl first, their `#include` lines removed (readers
// get a schema as one self-contained text).
#pragma once

#include <string>

namespace fn {

/// The IDL text that defines every registered message type (see above).
std::string idl_schema_text();

/// Adds the text of one IDL file, under its file name ("nav.idl"). Each
/// library that defines message types registers its file once, at static
/// initialisation; framework.idl is always included. Returns true.
bool register_idl_text(const std::string& file_name, const char* text);

}  // namespace fn
