#include "cli/output.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace roadfuse::cli {

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

TextTable::TextTable(std::vector<std::string> header) : header_(std::move(header)) {}

void TextTable::add_row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }

void TextTable::print(std::ostream& out) const {
    std::vector<std::size_t> width(header_.size());
    for (std::size_t c = 0; c < header_.size(); ++c) width[c] = header_[c].size();
    for (const auto& r : rows_)
        for (std::size_t c = 0; c < r.size() && c < width.size(); ++c)
            width[c] = std::max(width[c], r[c].size());
    auto line = [&](const std::vector<std::string>& cells) {
        for (std::size_t c = 0; c < width.size(); ++c) {
            const std::string s = c < cells.size() ? cells[c] : "";
            out << (c ? "  " : "") << std::setw(static_cast<int>(width[c]))
                << (c == 0 ? std::left : std::right) << s;
        }
        out << "\n";
    };
    line(header_);
    for (const auto& r : rows_) line(r);
}

double checked_positive(double v, const std::string& what, const SourceLocation& where) {
    if (!std::isfinite(v) || v <= 0.0) {
        std::ostringstream s;
        s << what << " " << v << ": must be a positive finite number";
        throw InputError(where, s.str());
    }
    return v;
}

std::string fixed(double v, int digits) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

}  // namespace roadfuse::cli
