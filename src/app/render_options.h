// What `render` takes from its options for every video it writes, a timeline's or each
// of a sweep's variations.
#pragma once

#include <string>

#include "app/cli_args.h"
#include "render/render_video.h"
#include "timeline/timeline.h"

namespace omokage {

/// The kind of output by its name; a device or pipe gets MP4, and a link goes by its
/// target's name. InputError for a name render does not write.
OutputKind KindOfOutput(const std::string& path);

/// The timeline's encoding with --crf and --preset applied.
VideoSettings EncoderFor(const Timeline& t, const ParsedArgs& args);

/// Refused before anything is loaded: otherwise libx264 runs out of memory midway.
/// `videos_at_once` such jobs run together.
void CheckMemoryFits(const RenderJob& job, const std::string& timeline_file,
                     int videos_at_once = 1);

/// `render` of a timeline with a `sweep:` section (cmd_render_sweep.cpp).
int RunRenderSweep(const ParsedArgs& args);

}  // namespace omokage
