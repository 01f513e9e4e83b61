#pragma once
// Every --json document starts from this envelope: schema_version and the tool version.
#include <nlohmann/json.hpp>

namespace roadfuse {

/// A JSON object with `schema_version` and `roadfuse_version` set.
nlohmann::json json_envelope();

}  // namespace roadfuse
