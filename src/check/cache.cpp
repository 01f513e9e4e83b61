#include "check/cache.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"

namespace roadfuse::check {
namespace fs = std::filesystem;

std::uint64_t fnv1a64(std::string_view bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string hex64(std::uint64_t v) {
    static const char* digits = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = digits[v & 0xf];
    return s;
}

fs::path default_cache_dir() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "roadfuse";
    if (const char* home = std::getenv("HOME"); home && *home)
        return fs::path(home) / ".cache" / "roadfuse";
    return fs::temp_directory_path() / "roadfuse-cache";
}

ResultCache::ResultCache(fs::path dir) : dir_(std::move(dir)) {}

fs::path ResultCache::entry_path(std::string_view key) const {
    return dir_ / (hex64(fnv1a64(key)) + ".json");
}

Lookup ResultCache::load(std::string_view key, nlohmann::json& payload) const {
    if (!enabled()) return Lookup::Miss;
    std::ifstream in(entry_path(key), std::ios::binary);
    if (!in) return Lookup::Miss;
    std::ostringstream text;
    text << in.rdbuf();
    const auto entry = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
    if (entry.is_discarded() || !entry.is_object() || !entry.contains("payload") ||
        !entry.contains("checksum") || !entry.contains("key")) {
        return Lookup::Corrupt;
    }
    if (!entry["key"].is_string() || entry["key"].get<std::string>() != key) return Lookup::Corrupt;
    const std::string body = entry["payload"].dump();
    if (!entry["checksum"].is_string() || entry["checksum"].get<std::string>() != hex64(fnv1a64(body)))
        return Lookup::Corrupt;
    payload = entry["payload"];
    return Lookup::Hit;
}

bool ResultCache::store(std::string_view key, const nlohmann::json& payload) const {
    if (!enabled()) return false;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    nlohmann::json entry = {{"key", std::string(key)},
                            {"payload", payload},
                            {"checksum", hex64(fnv1a64(payload.dump()))}};
    try {
        write_file_atomic(entry_path(key), entry.dump(), Durability::unflushed);
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace roadfuse::check
