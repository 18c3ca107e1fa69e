// The ceiling of kao's ray throughput, measured by tools/bench in the same run as the frame and on
// the very scene kao traced for it: Embree alone (RayScene::count_hits, count_occluded: nothing
// made of the hits), every core. Coherent rays are the frame's camera rays through its pixel
// centres inside camera_reach (those that may meet the scene, the ones kao traces: it culls the
// rest without tracing), in row order, traced one by one and in packets of 8 along the rows; incoherent rays
// start at random points on the frame's mesh and leave in cosine-distributed directions about
// the surface's normal, as shadow and environment rays do, traced as occlusion rays. Rates are
// rays per second of tracing on all threads (each block's trace timed, summed over threads).
#pragma once
#include "image/film.h"
#include "render/film_camera.h"
#include "render/integrator.h"
#include "render/ray_scene.h"
#include <cstdint>

namespace kao {

struct RayCeiling {
    size_t coherent_rays = 0, incoherent_rays = 0;  // per pass
    int passes = 0, threads = 0;
    double coherent_rays_per_second = 0;         // packets of 8 (the best of the passes)
    double coherent_single_rays_per_second = 0;  // one at a time
    double incoherent_rays_per_second = 0;       // one at a time (how kao traces shadow rays)
    double incoherent_packet_rays_per_second = 0;
    double coherent_hit_fraction = 0, incoherent_blocked_fraction = 0;
};

// Measures the ceiling on `scene` through `camera` over `film`'s pixels (its data window, at the
// frame's time `frame_time`); incoherent rays as many as the film has pixels, from a fixed seed.
RayCeiling measure_ray_ceiling(const RayScene& scene, const FilmCamera& camera, const Film& film, float frame_time,
                               int passes = 3);

}  // namespace kao
