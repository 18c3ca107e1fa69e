// HeadModel: shapes and landmark points of the morphable head.
#include "face/head_model.h"

namespace kao {

Eigen::VectorXd HeadModel::shape(const Eigen::VectorXd& c, const Eigen::VectorXd& e) const {
    Eigen::VectorXd x = neutral;
    if (c.size() > 0) x += identity.leftCols(c.size()).cast<double>() * c;
    if (e.size() > 0) x += expression.leftCols(e.size()).cast<double>() * e;
    return x;
}

Vec3d HeadModel::landmark(const Eigen::VectorXd& s, const std::string& name) const {
    const ModelPoint& p = landmarks.at(name);
    Vec3d out(0.0);
    for (size_t k = 0; k < p.vertices.size(); ++k) out += vertex(s, p.vertices[k]) * p.weights[k];
    return out;
}

int HeadModel::expression_index(const std::string& name) const {
    for (size_t k = 0; k < expression_names.size(); ++k)
        if (expression_names[k] == name) return int(k);
    return -1;
}

}  // namespace kao
