// omokage join PIECE... -o OUT.mp4: the pieces of one render (render --frames A:B),
// joined without re-encoding.
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "util/error.h"
#include "util/interrupt.h"
#include "video/join_videos.h"

namespace omokage {
namespace {

const char kUsage[] =
    "usage: omokage join PIECE.mp4... -o OUT.mp4\n\n"
    "Joins the pieces of one render, in the order given, into one video without\n"
    "re-encoding: each piece's frames, voice and subtitles follow the piece before. The\n"
    "pieces are what `omokage render TIMELINE --frames A:B` wrote for consecutive ranges\n"
    "(A:B, B:C, ...) with the same options; MP4 or MOV, and OUT of the same kind.\n"
    "tools/render-parallel.sh renders the pieces on several machines and joins them.\n"
    "  -o OUT         the joined video (.mp4 or .mov)\n";

}  // namespace

int RunJoin(const Args& argv) {
  const ParsedArgs args = ParseArgs("join", argv, {"output"}, {"help"});
  if (args.Has("help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  const auto output = args.Get("output");
  if (!output) throw InputError("join wants -o OUT.mp4 (see 'omokage join --help')");
  if (args.positional.empty()) {
    throw InputError("join wants the pieces to join, in order (see 'omokage join --help')");
  }
  InstallInterruptHandlers();
  JoinVideos(args.positional, *output);
  return 0;
}

}  // namespace omokage
