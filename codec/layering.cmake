# The dependency rule of codec/ (docs/architecture.md, top): every block may include itself and
# blocks of a lower level, never a block of its own level or above, and nothing of the front ends
# or of GL. Run as `cmake -DCODEC_DIR=<dir> -P layering.cmake`; exits non-zero naming every
# violating include. The build runs it before compiling edmc_codec, and a test runs it on a
# deliberately bad tree to prove that it fails.
#
#   level 0  core                    status, byte/bit I/O, CRC, files, progress, stream constants
#   level 1  geometry                mesh, normals, topology, rotations, BVH, surface sampling
#   level 2  io, iframe, entropy     mesh files and sequences; Draco I-frames; entropy coders
#   level 3  deform, stream, residual, export  key nodes, binding, GT, the solver D, ADMM; .edm
#                                     chunks; per-vertex residuals; frames out to players
#                                     (.drc, .glb, manifest) and atomic output folders
#   level 4  metrics, refine, patch  METRO distances, sequence evaluation; refined references
#                                     (subdivision + displacements); topology patches and
#                                     deleted faces (method.md 7)
#   level 5  (files in codec/ itself) the pipeline: settings, encoder, decoder

if(NOT CODEC_DIR)
  message(FATAL_ERROR "layering.cmake: pass -DCODEC_DIR=<path to codec/>")
endif()

set(level_core 0)
set(level_geometry 1)
set(level_io 2)
set(level_iframe 2)
set(level_entropy 2)
set(level_deform 3)
set(level_stream 3)
set(level_residual 3)
set(level_export 3)
set(level_metrics 4)
set(level_refine 4)
set(level_patch 4)
set(level_top 5)

# The block of a path relative to codec/: its first folder, or "top" for files in codec/ itself.
function(block_of relative out)
  if(relative MATCHES "^([^/]+)/")
    set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  else()
    set(${out} "top" PARENT_SCOPE)
  endif()
endfunction()

set(violations "")
file(GLOB_RECURSE sources RELATIVE "${CODEC_DIR}" "${CODEC_DIR}/*.h" "${CODEC_DIR}/*.cpp")
foreach(file ${sources})
  block_of("${file}" block)
  if(NOT DEFINED level_${block})
    list(APPEND violations "codec/${file}: block '${block}' has no level in codec/layering.cmake")
    continue()
  endif()
  file(STRINGS "${CODEC_DIR}/${file}" includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line ${includes})
    if(line MATCHES "[<\"](app|render)/" OR line MATCHES "[<\"](GL|GLFW|EGL|GLES[0-9]*|imgui|backends)/"
       OR line MATCHES "[<\"]imgui[a-z_]*\\.h")
      list(APPEND violations "codec/${file}: front-end or GL include: ${line}")
    elseif(line MATCHES "\"codec/([^\"]+)\"")
      block_of("${CMAKE_MATCH_1}" target)
      if(NOT DEFINED level_${target})
        list(APPEND violations "codec/${file}: includes unknown block '${target}': ${line}")
      elseif(NOT target STREQUAL block AND NOT level_${target} LESS level_${block})
        list(APPEND violations
             "codec/${file}: ${block} (level ${level_${block}}) includes ${target} (level ${level_${target}}): ${line}")
      endif()
    endif()
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "codec layering violated (see codec/layering.cmake):\n  ${text}")
endif()
