#include "emit_util.h"

#include <kainjow/mustache.hpp>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "templates.h"

namespace magmpc::gen {

/// A C literal of the spec's precision: the value rounded to float and written with 9 significant digits
/// (float32), or 17 (float64), so that the literal reads back as exactly that value.
std::string c_literal(double value, Precision p) {
    char buf[64];
    if (p == Precision::kFloat32) std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(static_cast<float>(value)));
    else std::snprintf(buf, sizeof buf, "%.17g", value);
    std::string s = buf;
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return p == Precision::kFloat32 ? s + "f" : s;
}

std::string literals(const std::vector<double>& values, Precision p) {
    std::string out;
    for (double v : values) out += (out.empty() ? "" : ", ") + c_literal(v, p);
    return out;
}

std::string upper(std::string s) {
    for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string render(const std::string& template_name, const kainjow::mustache::data& context) {
    kainjow::mustache::mustache tmpl(template_text(template_name));
    // The output is C, not HTML: nothing may be escaped.
    tmpl.set_custom_escape([](const std::string& s) { return s; });
    const std::string out = tmpl.render(context);
    if (!tmpl.is_valid()) throw std::runtime_error(template_name + ": " + tmpl.error_message());
    return out;
}

std::string fnv1a64(const std::string& text) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

}  // namespace magmpc::gen
