// ARKit's names for the head model's expression shapes (arkit_shapes.h).
#include "arkit_shapes.h"

namespace kao {

std::vector<ArkitShape> arkit_shapes(const HeadModel& m) {
    std::vector<ArkitShape> out;
    for (const std::string& s : m.expression_names) {
        const bool left = s.size() > 2 && s.compare(s.size() - 2, 2, "_L") == 0;
        const bool right = s.size() > 2 && s.compare(s.size() - 2, 2, "_R") == 0;
        const std::string base = left || right ? s.substr(0, s.size() - 2) : s;
        if (base == "browInnerUp" || base == "cheekPuff") {
            if (left) out.push_back({base, {base + "_L", base + "_R"}});
            continue;
        }
        out.push_back({base + (left ? "Left" : right ? "Right" : ""), {s}});
    }
    return out;
}

Eigen::VectorXd arkit_weights(const HeadModel& m, const ArkitShape& s) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(Eigen::Index(m.expression_names.size()));
    for (const std::string& name : s.model_shapes) e[m.expression_index(name)] = 1.0;
    return e;
}

}  // namespace kao
