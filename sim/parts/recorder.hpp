#pragma once
// Keeps the Recording that pictures and the replay page draw: a frame every
// MissionOptions::record_every_s, and at the end the mission's events with its
// failures. Without record_every_s the recording is left empty.
#include "sim/parts/part.hpp"

namespace forager::sim {

class Recorder : public MissionPart {
public:
    Recorder(const Arena& arena, double every_s, MissionResult& res);
    void on_tick(const Tick& tick, MissionResult& res) override;
    void on_end(MissionResult& res) override;

private:
    double every_s_;   // sampling period; <= 0: no recording
    double next_ = 0;  // when the next frame is due
};

} // namespace forager::sim
