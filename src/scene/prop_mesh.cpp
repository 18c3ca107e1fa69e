// PropMesh: the shot's props gathered into the one static mesh the frame's ray scene traces.
#include "scene/prop_mesh.h"
#include "scene/shot.h"

namespace kao {

PropMesh combined_prop_mesh(const Shot& shot) {
    PropMesh all;
    bool any_uv = false;
    for (const Prop& p : shot.props) any_uv = any_uv || !p.mesh.texcoords.empty();
    for (size_t k = 0; k < shot.props.size(); ++k) {
        const PropMesh& m = shot.props[k].mesh;
        const uint32_t first = uint32_t(all.positions.size());
        all.positions.insert(all.positions.end(), m.positions.begin(), m.positions.end());
        all.normals.insert(all.normals.end(), m.normals.begin(), m.normals.end());
        if (any_uv) {
            if (m.texcoords.empty())
                all.texcoords.resize(all.positions.size(), Vec2f(0.0f));
            else
                all.texcoords.insert(all.texcoords.end(), m.texcoords.begin(), m.texcoords.end());
        }
        for (uint32_t i : m.indices) all.indices.push_back(first + i);
        const uint32_t first_slot = prop_slot(shot, k, 0);
        for (uint32_t material : m.triangle_material) all.triangle_material.push_back(first_slot + material);
    }
    return all;
}

}  // namespace kao
