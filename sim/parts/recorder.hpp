#pragma once
// Keeps the Recording that pictures and the replay page draw: a frame every
// MissionOptions::record_every_s. finish_recording adds the failures to its
// events once every part has ended; without record_every_s it empties it.
#include "sim/parts/part.hpp"

namespace forager::sim {

class Recorder : public MissionPart {
public:
    Recorder(const Arena& arena, double every_s, MissionResult& res);
    void on_tick(const Tick& tick, MissionResult& res) override;

private:
    double every_s_;   // sampling period; <= 0: no recording
    double next_ = 0;  // when the next frame is due
};

// After every part's on_end, so that a failure reported there is drawn too.
void finish_recording(MissionResult& res, double every_s);

} // namespace forager::sim
