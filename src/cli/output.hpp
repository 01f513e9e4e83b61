#pragma once
// Small helpers for the commands' human-readable and JSON output.
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace roadfuse::cli {

/// Prints a JSON document (pretty, with a trailing newline) to stdout.
void print_json(const nlohmann::json& j);

/// A plain text table with right-aligned numeric columns.
class TextTable {
public:
    explicit TextTable(std::vector<std::string> header);
    void add_row(std::vector<std::string> cells);
    void print(std::ostream& out) const;

private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

/// `v` when it is a positive finite number; otherwise throws InputError at `where` naming
/// `what` (an option or column) and the value.
double checked_positive(double v, const std::string& what, const SourceLocation& where = {});

/// Fixed-point formatting with `digits` decimals.
std::string fixed(double v, int digits);

}  // namespace roadfuse::cli
