#pragma once
// Material files (TOML, one per material, units in the key names) and the bundled set.
// The field table below is the single source for validation, `materials show` and the
// documentation of the format.
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "materials/material.hpp"

namespace roadfuse::materials {

/// One numeric field of a material file.
struct FieldSpec {
    std::string_view section;  ///< "matrix", "fibre" or "process"
    std::string_view key;      ///< with its unit suffix, e.g. "melt_density_kg_m3"
    double min;                ///< allowed range in the file's unit
    double max;
    bool min_inclusive;
    bool max_inclusive;
    std::string_view description;
};

/// Every numeric field a material file may carry.
const std::vector<FieldSpec>& material_fields();

/// Parses and validates TOML text. `source` names the file in error messages.
/// Throws InputError naming the file, line, key, value and allowed range.
Material parse_material(std::string_view toml_text, const std::string& source);

/// Names of the materials compiled into the binary ("onyx" first: the default).
std::vector<std::string> bundled_material_names();

/// A bundled material by name, or a material file by path. Throws InputError otherwise.
Material load_material(const std::string& name_or_path);

/// JSON with top-level name, matrix, fibre, composite and process; units in key names.
nlohmann::json material_to_json(const Material& m);

}  // namespace roadfuse::materials
