#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <utility>
#include <vector>

#include "cli/run_cli.hpp"

namespace roadfuse::test {
namespace {
namespace fs = std::filesystem;

std::string sample(const std::string& name) {
    return std::string(ROADFUSE_SOURCE_DIR) + "/gcode/" + name;
}

fs::path temp_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("roadfuse-check-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// Onyx with the clogging document's longest fibres at its highest fraction (L 0.45 mm at
// 26.68 %), as a material file: Tier A predicts a clog in the G-code's nozzle.
fs::path long_fibre_material(const fs::path& dir) {
    std::ifstream in(std::string(ROADFUSE_SOURCE_DIR) + "/materials/onyx.toml");
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto set = [&](const std::string& key, const std::string& line) {
        const std::size_t at = s.find("\n" + key + " ");
        const std::size_t end = s.find('\n', at + 1);
        s.replace(at + 1, end - at - 1, line);
    };
    set("length_mm", "length_mm = 0.45");
    set("volume_fraction", "volume_fraction = 0.2668");
    const fs::path f = dir / "onyx-long-fibres.toml";
    std::ofstream(f) << s;
    return f;
}

TEST(CheckCli, ClogWarningAndFailOnClog) {
    const fs::path dir = temp_dir("clog");
    const std::string mat = long_fibre_material(dir).string();
    const std::string g = sample("paper-case-d-two-roads.gcode");
    const auto warn = run_cli("check --no-cache --material " + mat + " " + g);
    EXPECT_EQ(warn.exit_code, 0) << warn.err;  // a warning, not a finding
    EXPECT_NE(warn.out.find(g + ": warning: "), std::string::npos) << warn.out;
    EXPECT_NE(warn.out.find("predicted to clog"), std::string::npos) << warn.out;
    EXPECT_EQ(run_cli("check --no-cache --fail-on clog --material " + mat + " " + g).exit_code, 1);
    const auto js = run_cli("check --no-cache --json --material " + mat + " " + g);
    ASSERT_EQ(js.exit_code, 0) << js.err;
    const auto j = nlohmann::json::parse(js.out)["clog"];
    EXPECT_EQ(j["verdict"], "clog");
    EXPECT_EQ(j["tier"], "A");
    EXPECT_GT(j["nozzle_mm"].get<double>(), 0.1);
    EXPECT_GE(j["tent_number"].get<double>(), 1.0);
    fs::remove_all(dir);
}

TEST(CheckCli, ClogVerdictIsReportedWhenItFlows) {
    const std::string g = sample("paper-case-d-two-roads.gcode");
    const auto js = run_cli("check --no-cache --json " + g);
    ASSERT_EQ(js.exit_code, 0) << js.err;
    const std::string verdict = nlohmann::json::parse(js.out)["clog"]["verdict"];
    EXPECT_NE(verdict, "clog");  // Onyx: 0.12 mm fibres at 12.1 %
    const auto text = run_cli("check --no-cache " + g);
    EXPECT_NE(text.out.find("clogging (Tier A, "), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("): " + verdict + " (crowding"), std::string::npos) << text.out;
    EXPECT_EQ(text.out.find("predicted to clog"), std::string::npos) << text.out;
    EXPECT_EQ(run_cli("check --no-cache --fail-on clog " + g).exit_code, 0);
}

TEST(CheckCli, ExitCodesGateThePrint) {
    EXPECT_EQ(run_cli("check --no-cache " + sample("square-sound.gcode")).exit_code, 0);
    EXPECT_EQ(run_cli("check --no-cache " + sample("paper-case-d-two-roads.gcode")).exit_code, 0);
    // Case E is joined with a gap: passes the default gate, fails --fail-on partial.
    EXPECT_EQ(run_cli("check --no-cache " + sample("paper-case-e-two-roads.gcode")).exit_code, 0);
    EXPECT_EQ(run_cli("check --no-cache --fail-on partial " + sample("paper-case-e-two-roads.gcode")).exit_code, 1);
    EXPECT_EQ(run_cli("check --no-cache " + sample("square-underextruded.gcode")).exit_code, 1);
}

TEST(CheckCli, TextReportHasGnuStyleFindingsAndRecommendations) {
    const auto r = run_cli("check --no-cache " + sample("square-underextruded.gcode"));
    EXPECT_NE(r.out.find(sample("square-underextruded.gcode") + ":"), std::string::npos);
    EXPECT_NE(r.out.find(": warning: layer 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("separated"), std::string::npos);
    EXPECT_NE(r.out.find("critical spacing"), std::string::npos);
    EXPECT_NE(r.out.find("recommendations"), std::string::npos);
    EXPECT_NE(r.out.find("PrusaSlicer"), std::string::npos);
}

TEST(CheckCli, JsonHasTheDocumentedKeys) {
    const auto r = run_cli("check --no-cache --json " + sample("paper-case-e-two-roads.gcode"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* k : {"pairs_checked", "classes", "simulated_classes", "cache_hits", "summary",
                          "findings", "schema_version"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["summary"]["partial"], 1);
    EXPECT_TRUE(j["capillary_note"].is_null());  // nothing simulated at geometric fidelity
    EXPECT_EQ(j["coupled_stokes"], false);
    const auto& f = j["findings"].at(0);
    for (const char* k : {"layer", "z_mm", "lines", "features", "spacing_mm", "layer_height_mm",
                          "state", "void_fraction", "critical_spacing_mm", "model"})
        EXPECT_TRUE(f.contains(k)) << k;
    EXPECT_EQ(f["state"], "partial");
    EXPECT_NEAR(f["spacing_mm"].get<double>(), 0.70, 0.001);
    EXPECT_EQ(f["model"], "geometric");
}

TEST(CheckCli, CsvAndMapsAreWritten) {
    const fs::path d = temp_dir("out");
    const auto r = run_cli("check --no-cache --json --csv " + (d / "pairs.csv").string() + " --svg " +
                           (d / "svg").string() + " --png " + (d / "png").string() + " " +
                           sample("square-sound.gcode"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string csv = read_text(d / "pairs.csv");
    const long pairs = nlohmann::json::parse(r.out)["pairs_checked"].get<long>();
    EXPECT_GT(pairs, 100);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), pairs + 1);  // header + one row a pair
    EXPECT_TRUE(fs::exists(d / "svg" / "layer-0000.svg"));
    EXPECT_TRUE(fs::exists(d / "png" / "layer-0003.png"));
    EXPECT_NE(read_text(d / "svg" / "layer-0000.svg").find("fused"), std::string::npos);
    fs::remove_all(d);
}

TEST(CheckCli, CacheHitMissAndCorruptEntry) {
    const fs::path d = temp_dir("cache");
    const std::string args = "check --json --cache " + d.string() + " " + sample("square-underextruded.gcode");
    const auto first = nlohmann::json::parse(run_cli(args).out);
    EXPECT_EQ(first["cache_hits"], 0);
    const auto second = nlohmann::json::parse(run_cli(args).out);
    EXPECT_EQ(second["cache_hits"], second["classes"]);
    EXPECT_EQ(second["summary"], first["summary"]);
    for (const auto& e : fs::directory_iterator(d)) std::ofstream(e.path(), std::ios::trunc) << "{\"garbage";
    const auto third = nlohmann::json::parse(run_cli(args).out);
    EXPECT_EQ(third["cache_hits"], 0);  // every damaged entry detected and recomputed
    EXPECT_EQ(third["summary"], first["summary"]);
    const auto fourth = nlohmann::json::parse(run_cli(args).out);
    EXPECT_EQ(fourth["cache_hits"], fourth["classes"]);
    fs::remove_all(d);
}

TEST(CheckCli, TwoConcurrentRunsShareACache) {
    const fs::path d = temp_dir("concurrent");
    const std::string args = "check --json --cache " + d.string() + " " + sample("square-sound.gcode");
    CliResult a, b;
    std::thread ta([&] { a = run_cli(args); });
    std::thread tb([&] { b = run_cli(args); });
    ta.join();
    tb.join();
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.err;
    EXPECT_EQ(nlohmann::json::parse(a.out)["summary"], nlohmann::json::parse(b.out)["summary"]);
    const auto again = nlohmann::json::parse(run_cli(args).out);
    EXPECT_EQ(again["cache_hits"], again["classes"]);
    for (const auto& e : fs::directory_iterator(d))
        EXPECT_EQ(e.path().extension(), ".json") << e.path();  // no temporaries left
    fs::remove_all(d);
}

TEST(CheckCli, FlowRatioAndCalibration) {
    EXPECT_EQ(run_cli("check --no-cache --flow-ratio 0.8 " + sample("square-sound.gcode")).exit_code, 1);
    EXPECT_EQ(run_cli("check --no-cache --flow-ratio 0 " + sample("square-sound.gcode")).exit_code, 2);
    // A calibration measured on this printer: every road comes out at 80 % of what was commanded.
    const fs::path d = temp_dir("calibration");
    {
        std::ofstream csv(d / "m.csv");
        csv << "nozzle_height_mm,area_mm2,speed_mm_s,commanded_area_mm2\n"
            << "0.2,0.0651,40,0.0814\n0.2,0.0651,60,0.0814\n";
    }
    ASSERT_EQ(run_cli("calibrate --csv " + (d / "m.csv").string() + " -o " + (d / "cal.toml").string()).exit_code, 0);
    const auto r = run_cli("check --no-cache --json --calibration " + (d / "cal.toml").string() + " " +
                           sample("square-sound.gcode"));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["summary"]["fused"], 0);
    EXPECT_EQ(run_cli("check --no-cache --calibration /nonexistent.toml " + sample("square-sound.gcode")).exit_code, 2);
    fs::remove_all(d);
}

// At a particle fidelity the undecided class of the document's case E is simulated: its
// prediction comes from the coarse MPS model, with spacings from the simulated search.
TEST(CheckCli, CoarseFidelitySimulatesTheUndecidedClass) {
    const auto r = run_cli("check --no-cache --fidelity coarse --json " +
                           sample("paper-case-e-two-roads.gcode"));
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_GE(j["simulated_classes"].get<int>(), 1);
    // simulated with surface tension: the creep caveat comes with the result
    EXPECT_NE(j["capillary_note"].get<std::string>().find("uncertain"), std::string::npos);
    bool simulated = false;
    for (const auto& c : j["findings"]) {
        if (c["model"].get<std::string>().rfind("coarse", 0) != 0) continue;
        simulated = true;
        const double crit = c["critical_spacing_mm"], full = c["full_fusion_spacing_mm"];
        EXPECT_GT(crit, 0.55);
        EXPECT_LT(crit, 0.85);
        EXPECT_LE(full, crit);
    }
    EXPECT_TRUE(simulated) << r.out.substr(0, 2000);
}

// --simulate-all sends a class the screen decided (case D: fused) to the particle model too.
TEST(CheckCli, SimulateAllSimulatesADecidedClass) {
    const auto r = run_cli("check --no-cache --fidelity coarse --simulate-all --json " +
                           sample("paper-case-d-two-roads.gcode"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["simulated_classes"], j["classes"]);
    for (const auto& f : j["findings"])
        EXPECT_EQ(f["model"].get<std::string>().rfind("coarse", 0), 0u) << f["model"];
    EXPECT_EQ(run_cli("check --no-cache --simulate-all " + sample("paper-case-d-two-roads.gcode")).exit_code, 2);
    const auto coupled = run_cli("check --no-cache --coupled-stokes " + sample("paper-case-d-two-roads.gcode"));
    EXPECT_EQ(coupled.exit_code, 2);
    EXPECT_NE(coupled.err.find("--coupled-stokes: needs a particle --fidelity"), std::string::npos) << coupled.err;
}

TEST(CheckCli, BadInputExitsTwo) {
    const auto missing = run_cli("check /nonexistent/part.gcode");
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("/nonexistent/part.gcode"), std::string::npos);
    EXPECT_EQ(run_cli("check --no-cache --fidelity ultra " + sample("square-sound.gcode")).exit_code, 2);
    EXPECT_EQ(run_cli("check --no-cache --fail-on never " + sample("square-sound.gcode")).exit_code, 2);
    EXPECT_EQ(run_cli("check --no-cache --layers 5-2 " + sample("square-sound.gcode")).exit_code, 2);
    EXPECT_EQ(run_cli("check --no-cache --material nosuch " + sample("square-sound.gcode")).exit_code, 2);
}

// Each number is refused before the G-code is read, in the style `roadfuse: --option VALUE: why`,
// so a bad option can never pass the gate with nothing checked.
TEST(CheckCli, BadNumbersAreRefusedNamingTheOption) {
    const std::string g = " " + sample("paper-case-d-two-roads.gcode");
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"--filament-diameter 0", "--filament-diameter 0: "},
        {"--filament-diameter nan", "--filament-diameter nan: "},
        {"--margin nan", "--margin nan: "},
        {"--margin -1", "--margin -1: "},
        {"--margin inf", "--margin inf: "},
        {"--nozzle 0", "--nozzle 0: "},
        {"--nozzle -0.4", "--nozzle -0.4: "},
        {"--time-limit -1", "--time-limit -1: "},
        {"--time-limit nan", "--time-limit nan: "},
        {"--threads -1", "--threads -1: "},
        {"--max-simulations -1", "--max-simulations -1: "}};
    for (const auto& [args, message] : bad) {
        const auto r = run_cli("check --no-cache " + args + g);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
        EXPECT_EQ(r.err.rfind("roadfuse: " + message, 0), 0u) << args << ": " << r.err;
        EXPECT_EQ(r.out, "") << args;
    }
    // The edges that are allowed still run.
    EXPECT_EQ(run_cli("check --no-cache --margin 0 --threads 1 --time-limit 0 --max-simulations 0" + g).exit_code, 0);
}

// A margin at or above a class's full-fusion spacing leaves no spacing to print at: said so,
// with no slicer settings computed from a zero spacing (and null in the JSON).
TEST(CheckCli, MarginBeyondTheFullFusionSpacingLeavesNoSpacing) {
    const std::string g = " " + sample("square-underextruded.gcode");
    auto r = run_cli("check --no-cache --margin 1" + g);
    EXPECT_NE(r.out.find("no spacing to print at: --margin is not below the full-fusion spacing"),
              std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("extrusion multiplier"), std::string::npos) << r.out;
    r = run_cli("check --no-cache --json --margin 1" + g);
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_FALSE(j["findings"].empty());
    EXPECT_TRUE(j["findings"][0]["recommended_spacing_mm"].is_null());
}

// A nozzle wider than the clogging model's bore is reported in check's terms (the nozzle and
// the bore), not with the options of `roadfuse clog`.
TEST(CheckCli, NozzleWiderThanTheBoreIsReportedInCheckTerms) {
    const std::string g = " " + sample("paper-case-d-two-roads.gcode");
    const auto r = run_cli("check --no-cache --nozzle 2.5" + g);
    EXPECT_NE(r.out.find("clogging not assessed: the 2.50 mm nozzle (from --nozzle) is not narrower "
                         "than the 2.00 mm bore"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("--bore"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("--outlet"), std::string::npos) << r.out;
    const auto js = run_cli("check --no-cache --json --nozzle 2.5" + g);
    const auto j = nlohmann::json::parse(js.out)["clog"];
    EXPECT_TRUE(j["verdict"].is_null());
    EXPECT_NE(j["note"].get<std::string>().find("2.00 mm bore"), std::string::npos) << j;
    EXPECT_EQ(j["nozzle_source"], "option");
}

// A G-code that names no nozzle: the Tier A line says the 0.40 mm nozzle was assumed.
TEST(CheckCli, AssumedNozzleIsSaidSo) {
    const fs::path dir = temp_dir("assumed-nozzle");
    std::string text = read_text(sample("paper-case-d-two-roads.gcode"));
    const std::size_t at = text.find("; nozzle_diameter = ");
    ASSERT_NE(at, std::string::npos);
    text.erase(at, text.find('\n', at) + 1 - at);
    const fs::path g = dir / "no-nozzle.gcode";
    std::ofstream(g) << text;
    const auto r = run_cli("check --no-cache " + g.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("clogging (Tier A, 0.40 mm nozzle, assumed: not in the G-code; --nozzle to set it): "),
              std::string::npos) << r.out;
    const auto js = run_cli("check --no-cache --json " + g.string());
    EXPECT_EQ(nlohmann::json::parse(js.out)["clog"]["nozzle_source"], "assumed");
    // Named by the G-code or the option: not called assumed.
    const auto named = run_cli("check --no-cache " + sample("paper-case-d-two-roads.gcode"));
    EXPECT_NE(named.out.find("clogging (Tier A, 0.40 mm nozzle): "), std::string::npos) << named.out;
    const auto jn = run_cli("check --no-cache --json " + sample("paper-case-d-two-roads.gcode"));
    EXPECT_EQ(nlohmann::json::parse(jn.out)["clog"]["nozzle_source"], "settings");
    const auto jo = run_cli("check --no-cache --json --nozzle 0.4 " + g.string());
    EXPECT_EQ(nlohmann::json::parse(jo.out)["clog"]["nozzle_source"], "option");
    fs::remove_all(dir);
}

TEST(CheckCli, EveryCorpusFileIsCheckedAtGeometricFidelity) {
    const fs::path corpus = fs::path(ROADFUSE_SHARED_DIR) / "gcode-corpus";
    ASSERT_TRUE(fs::is_directory(corpus)) << corpus;
    int files = 0;
    for (const auto& e : fs::directory_iterator(corpus)) {
        if (e.path().extension() != ".gcode") continue;
        const auto r = run_cli("check --no-cache --json \"" + e.path().string() + "\"");
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << e.path() << ": " << r.err;
        const auto j = nlohmann::json::parse(r.out, nullptr, false);
        ASSERT_FALSE(j.is_discarded()) << e.path();
        EXPECT_GT(j["pairs_checked"].get<long>(), 0) << e.path();
        const auto& s = j["summary"];
        EXPECT_EQ(s["fused"].get<long>() + s["partial"].get<long>() + s["separated"].get<long>() +
                      s["not_assessed"].get<long>(),
                  j["pairs_checked"].get<long>());
        ++files;
    }
    EXPECT_EQ(files, 15);
}

}  // namespace
}  // namespace roadfuse::test
