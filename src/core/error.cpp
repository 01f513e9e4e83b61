#include "core/error.hpp"

namespace roadfuse {

std::string format_location(const SourceLocation& where) {
    if (where.file.empty()) return {};
    std::string s;
    s.append(where.file);
    if (where.line) {
        s.push_back(':');
        s.append(std::to_string(*where.line));
    }
    s.append(": ");
    return s;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(format_location(where) + message),
      where_(std::move(where)),
      message_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), message_(message) {}

}  // namespace roadfuse
