# One library per stage; a stage uses only stages above it in this list.
#   util       errors with file:line:col, files in and out, YAML nodes, small helpers
#   geometry   method §2: feature points for any pose and expression (Eigen only, no I/O)
#   texture    method §3: per-triangle weighted warping, culling, depth order, compositing
#   actor      actor manifests and folders, .pts and mesh files
#   engine     an actor's geometry + texture together: one synthesized face per request
#   synthetic  the built-in 3D actor with known true views
#   speech     text -> voice and phoneme timing -> mouth-shape weights (espeak-ng); recordings
#              in any audio file through libavformat/libavcodec/libswresample
#   timeline   keyframe timelines: loading, easing, per-frame state
#   video      MP4 writing through libavformat/libavcodec (depends only on util)
#   render     timeline -> frames -> video: the main job's pipeline
#   landmarks  feature points found in photos (dlib)
#   app        the command line
foreach(stage util geometry texture actor engine synthetic speech timeline video render landmarks app)
  add_subdirectory(${stage})
endforeach()
