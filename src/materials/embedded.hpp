#pragma once
// The bundled material files, compiled into the binary so that roadfuse runs anywhere.
#include <string_view>
#include <vector>

namespace roadfuse::materials {

struct EmbeddedMaterial {
    std::string_view name;
    std::string_view toml;
};

/// Bundled materials, sorted by name (generated at build time from materials/*.toml).
const std::vector<EmbeddedMaterial>& embedded_materials();

}  // namespace roadfuse::materials
