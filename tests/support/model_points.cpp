// The model's neutral head as feature points, from the shared (vendored) head model.
#include "support/model_points.h"
#include "face/landmarks.h"
#include "io/head_model_file.h"

namespace kao::test {

std::vector<FeaturePoint> model_neutral_points() {
    const HeadModel& m = *shared_head_model();
    std::vector<FeaturePoint> points;
    for (const Landmark& l : landmark_table())
        points.push_back({l.name, m.landmark(m.neutral, l.name), kKnownAll, 0, false});
    return points;
}

}  // namespace kao::test
