#pragma once
// On-disk cache of class predictions. An entry is keyed by a hash of everything the result
// depends on (the class conditions, the material, the fidelity, the tool version); it is
// written atomically (temporary file + rename), so concurrent runs and crashes never leave a
// partial entry, and it carries a checksum, so an entry damaged on disk is detected and
// recomputed instead of trusted.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace roadfuse::check {

/// 64-bit FNV-1a of a byte string (stable across runs and machines).
std::uint64_t fnv1a64(std::string_view bytes);

/// 16 lower-case hex digits.
std::string hex64(std::uint64_t v);

/// The default cache directory: $XDG_CACHE_HOME/roadfuse, else $HOME/.cache/roadfuse,
/// else a folder under the system temporary directory.
std::filesystem::path default_cache_dir();

enum class Lookup { Hit, Miss, Corrupt };

class ResultCache {
public:
    /// A cache in `dir` (created on first store). An empty path disables caching.
    explicit ResultCache(std::filesystem::path dir);

    bool enabled() const { return !dir_.empty(); }

    /// Looks up `key`; on a hit `payload` receives the stored JSON.
    Lookup load(std::string_view key, nlohmann::json& payload) const;

    /// Stores `payload` under `key` atomically. Failures to write are not fatal (a cache is
    /// an optimisation): they return false.
    bool store(std::string_view key, const nlohmann::json& payload) const;

    std::filesystem::path entry_path(std::string_view key) const;

private:
    std::filesystem::path dir_;
};

}  // namespace roadfuse::check
