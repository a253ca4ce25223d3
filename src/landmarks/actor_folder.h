// An actor's folder written all at once: into a temporary folder beside the destination,
// then renamed onto it, so the destination is either as before or complete.
#pragma once

#include <string>

#include "actor/actor.h"

namespace omokage {

/// InputError unless `dir` can receive an actor: absent, an empty folder, or (with
/// `replace`) any folder. Call it before slow work so that a bad -o fails at once.
void CheckActorFolder(const std::string& dir, bool replace);

/// SaveActor into a temporary folder beside `dir`, then the rename. With `replace`, an
/// existing `dir` is moved aside first and removed once the new one is in place.
void SaveActorFolder(const Actor& actor, const std::string& dir, bool replace);

}  // namespace omokage
