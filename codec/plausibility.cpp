#include "codec/plausibility.h"

#include <cmath>
#include <cstdio>

#include "codec/core/format.h"

namespace edmc {

Status CheckDecodedFrame(const Mesh& mesh, const Aabb& bbox) {
  const Vec3 centre = bbox.center();
  const double diagonal = bbox.diagonal(), reach = double(format::kMaxDecodedReach) * diagonal;
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3& p = mesh.positions[v];
    const double distance = (p - centre).cast<double>().norm();
    if (p.allFinite() && distance <= reach) continue;
    char why[200];
    if (!p.allFinite())
      std::snprintf(why, sizeof why, "vertex %zu: decoded position (%g, %g, %g) is not finite", v, double(p.x()),
                    double(p.y()), double(p.z()));
    else
      std::snprintf(why, sizeof why,
                    "vertex %zu: decoded position (%g, %g, %g) is %.3g bbox diagonals from the bbox centre "
                    "(at most %g): implausible stream",
                    v, double(p.x()), double(p.y()), double(p.z()), distance / diagonal, double(format::kMaxDecodedReach));
    return CorruptStream(why);
  }
  return Status::Ok();
}

}  // namespace edmc
