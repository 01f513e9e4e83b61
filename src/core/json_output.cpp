#include "core/json_output.hpp"

#include "core/version.hpp"

namespace roadfuse {

nlohmann::json json_envelope() {
    nlohmann::json j = nlohmann::json::object();
    j["schema_version"] = kSchemaVersion;
    j["roadfuse_version"] = kVersion;
    return j;
}

}  // namespace roadfuse
