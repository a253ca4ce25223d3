// The subcommands of the omokage program. Each handler gets the arguments after its
// name, returns the exit status, and throws InputError (status 2) or Failure (1).
#pragma once

#include <string>
#include <vector>

namespace omokage {

using Args = std::vector<std::string>;

int RunRender(const Args& args);       // cmd_render.cpp
int RunJoin(const Args& args);         // cmd_join.cpp
int RunStill(const Args& args);        // cmd_still.cpp
int RunFrame(const Args& args);        // cmd_frame.cpp
int RunPoints(const Args& args);       // cmd_points.cpp
int RunCheck(const Args& args);        // cmd_check.cpp
int RunCues(const Args& args);         // cmd_cues.cpp
int RunActorSynth(const Args& args);   // cmd_actor_synth.cpp
int RunActorBuild(const Args& args);   // cmd_actor_build.cpp
int RunActorPoints(const Args& args);  // cmd_actor_points.cpp
int RunActorSheet(const Args& args);   // cmd_actor_sheet.cpp

}  // namespace omokage
