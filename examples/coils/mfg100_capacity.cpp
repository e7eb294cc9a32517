// The largest rotating field B0 that the MFG-100 holds over a whole turn at 8 A in zero-gradient mode, at
// the centre, the faces, edges and corners of its 10 mm workspace, over every heading of the rolling plane.
// Uses the generated mapping's own rolling-field code (the amplitude it keeps when the request is too big).
//   mfg100_capacity [--markdown]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "mfg100_capacity.h"

namespace {

struct Place {
    const char* name;
    double x, y, z;  // mm
};

struct Capacity {
    double min_mT, max_mT, worst_heading_deg;
};

Capacity capacity_at(const Place& place) {
    static mfg100_capacity_workspace ws;
    mfg100_capacity_init(&ws);
    const double p[3] = {place.x * 1e-3, place.y * 1e-3, place.z * 1e-3};
    Capacity c{1e9, 0, 0};
    for (int deg = 0; deg < 360; deg += 5) {
        double currents[MFG100_CAPACITY_NUM_COILS];
        mfg100_capacity_roll_info info;
        if (mfg100_capacity_roll(&ws, p, 0.0, deg * M_PI / 180, currents, &info) > MFG100_CAPACITY_SATURATED) return {0, 0, 0};
        const double mT = info.amplitude * 1e3;
        if (mT < c.min_mT) {
            c.min_mT = mT;
            c.worst_heading_deg = deg;
        }
        c.max_mT = std::max(c.max_mT, mT);
    }
    return c;
}

}  // namespace

int main() {
    const std::vector<Place> places = {
        {"centre", 0, 0, 0},          {"face +x", 5, 0, 0},          {"face -x", -5, 0, 0},
        {"face +y", 0, 5, 0},         {"face -y", 0, -5, 0},         {"top (z = +5)", 0, 0, 5},
        {"bottom (z = -5)", 0, 0, -5}, {"edge (+5, +5, 0)", 5, 5, 0}, {"edge (-5, +5, 0)", -5, 5, 0},
        {"edge (-5, -5, 0)", -5, -5, 0}, {"edge (+5, -5, 0)", 5, -5, 0}, {"corner (+5, +5, +5)", 5, 5, 5},
        {"corner (-5, -5, -5)", -5, -5, -5}, {"corner (+5, -5, -5)", 5, -5, -5},
    };
    std::printf("| position [mm] | B0 held over a turn, worst heading [mT] | best heading [mT] | worst heading [deg] |\n");
    std::printf("|---|---:|---:|---:|\n");
    double overall = 1e9;
    for (const Place& pl : places) {
        const Capacity c = capacity_at(pl);
        overall = std::min(overall, c.min_mT);
        std::printf("| %s (%g, %g, %g) | %.2f | %.2f | %.0f |\n", pl.name, pl.x, pl.y, pl.z, c.min_mT, c.max_mT, c.worst_heading_deg);
    }
    // The whole workspace on a 1 mm grid (z = 0 plane, where the robot rolls, and the whole cube).
    double plane = 1e9, cube = 1e9;
    for (int ix = -5; ix <= 5; ++ix)
        for (int iy = -5; iy <= 5; ++iy)
            for (int iz = -5; iz <= 5; ++iz) {
                const Place pl{"", double(ix), double(iy), double(iz)};
                const double m = capacity_at(pl).min_mT;
                cube = std::min(cube, m);
                if (iz == 0) plane = std::min(plane, m);
            }
    std::printf("\nworst over the z = 0 plane (1 mm grid, every heading): %.2f mT; over the whole 10 mm cube: %.2f mT\n",
                plane, cube);
    return overall > 0 ? 0 : 1;
}
