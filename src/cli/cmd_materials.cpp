// `roadfuse materials list|show NAME [--json]`
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "core/json_output.hpp"
#include "materials/material_file.hpp"

namespace roadfuse::cli {
namespace {

struct MaterialsOptions {
    std::string name;
    bool json = false;
};

int list_materials(const MaterialsOptions& o) {
    const auto names = materials::bundled_material_names();
    if (o.json) {
        nlohmann::json j = json_envelope();
        j["materials"] = nlohmann::json::array();
        for (const auto& n : names) {
            const auto m = materials::load_material(n);
            j["materials"].push_back({{"name", m.name}, {"description", m.description},
                                      {"default", n == "onyx"}});
        }
        print_json(j);
        return kOk;
    }
    for (const auto& n : names) {
        const auto m = materials::load_material(n);
        std::cout << n << (n == "onyx" ? " (default)" : "") << "  " << m.description << "\n";
    }
    return kOk;
}

void print_section(const std::string& title, const nlohmann::json& j) {
    std::cout << title << "\n";
    for (const auto& [k, v] : j.items()) {
        std::cout << "  " << k << " = ";
        if (v.is_number_float()) std::cout << v.get<double>(); else std::cout << v;
        std::cout << "\n";
    }
}

int show_material(const MaterialsOptions& o) {
    const auto m = materials::load_material(o.name);
    nlohmann::json j = materials::material_to_json(m);
    if (o.json) {
        nlohmann::json env = json_envelope();
        env.update(j);
        print_json(env);
        return kOk;
    }
    std::cout << m.name << ": " << m.description << "\n(source: " << m.source << ")\n";
    for (const char* s : {"matrix", "fibre", "composite", "process"}) print_section(s, j[s]);
    return kOk;
}

}  // namespace

void add_materials(CLI::App& app, Runner& run) {
    auto opts = std::make_shared<MaterialsOptions>();
    auto* cmd = app.add_subcommand("materials", "List and show material properties");
    cmd->require_subcommand(1);
    auto* list = cmd->add_subcommand("list", "List the bundled materials");
    list->add_flag("--json", opts->json, "JSON output");
    list->callback([&run, opts] { run = [opts] { return list_materials(*opts); }; });
    auto* show = cmd->add_subcommand("show", "Show a material's matrix, fibre and composite data");
    show->add_option("name", opts->name, "Bundled material name or TOML file")->required();
    show->add_flag("--json", opts->json, "JSON output");
    show->callback([&run, opts] { run = [opts] { return show_material(*opts); }; });
}

}  // namespace roadfuse::cli
