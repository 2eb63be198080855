// The line writer (shader/writer.h).
#include "shader/writer.h"

namespace neatfx::shader {

void Writer::line(std::string_view line) {
    if (!line.empty()) text.append(static_cast<size_t>(4 * depth), ' ');
    text.append(line);
    text.push_back('\n');
}

std::string Writer::vec(int n) const {
    return (dialect == Dialect::Hlsl ? "float" : "vec") + std::to_string(n);
}

}  // namespace neatfx::shader
