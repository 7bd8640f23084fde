// The mission picture: each top-level state has its own colour, and the legend
// names the states the mission was in, no others.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sim/svg.hpp"

using namespace forager::sim;

TEST(MissionPicture, EveryTopLevelStateHasItsOwnColour) {
    std::set<std::string> colours;
    for (const char* s : {"Search", "Grasp", "Return", "Release", "Reopen", "ExitHome", "Night", "BatteryLow"})
        EXPECT_TRUE(colours.insert(state_colour(s)).second) << s << " shares a colour";
    EXPECT_EQ(colours.count(state_colour("NoSuchState")), 0u) << "an unknown state is drawn apart from the known ones";
}

TEST(MissionPicture, TheLegendNamesTheStatesTheMissionWasIn) {
    Recording rec;
    rec.title = "t";
    rec.state_index("Search/Wander");
    rec.state_index("Grasp");
    rec.state_index("Reopen");
    rec.state_index("Search/AvoidEdges/TurnOnLine");
    for (int i = 0; i < 4; ++i) {
        Frame f;
        f.t = i;
        f.x = 0.1 * i;
        f.state = i;
        rec.frames.push_back(f);
    }
    const std::string svg = mission_svg(rec);
    for (const char* s : {"Search", "Grasp", "Reopen"}) EXPECT_NE(svg.find(std::string(">") + s + "</text>"), std::string::npos) << s;
    for (const char* s : {"Return", "Release", "ExitHome", "Night", "BatteryLow"})
        EXPECT_EQ(svg.find(std::string(">") + s + "</text>"), std::string::npos) << s;
}
