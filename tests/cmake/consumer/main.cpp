// Prints the beacon's position seen from a rover at (10, 20, 30) m: the world's constant minus that.
#include <cstdio>

#include "beacon.hpp"

int main()
{
    beacon::World world;
    beacon::Inputs inputs;
    inputs.Rover.position = worldc::cartesian(10.0, 20.0, 30.0);
    worldc::Status status;
    const beacon::View& view = world.synchronize(inputs, status);
    if (!status.is_ok()) {
        std::fprintf(stderr, "synchronize failed: %s\n", status.what());
        return 1;
    }
    const worldc::Vec3 p = view.beacon_in_rover().xyz();
    std::printf("%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    return 0;
}
