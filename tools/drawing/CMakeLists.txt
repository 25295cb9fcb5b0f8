# The drawing module (docs/architecture.md, "The drawing module"): the CLI's drawing jobs (tools/poplar/drawing.h)
# as a shared library that poplar loads with dlopen the first time a command draws, so that the executable links
# no OpenCV. It is written next to the executable, where poplar looks for it; building poplar builds it too.
add_library(poplar_drawing MODULE drawing_module.cpp)
target_include_directories(poplar_drawing PRIVATE ${PROJECT_SOURCE_DIR}/tools/poplar)
target_link_libraries(poplar_drawing PRIVATE poplar::render poplar::plot poplar::draw poplar::garden poplar::solve
                                             poplar::validation poplar::stats)
# Only the factory is exported: the poplar libraries linked in stay private to the module (no symbol of the
# executable's copies is interposed), and the dynamic symbol table stays small.
set_target_properties(poplar_drawing PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                                LIBRARY_OUTPUT_DIRECTORY ${POPLAR_CLI_OUTPUT_DIR})
target_link_options(poplar_drawing PRIVATE -Wl,--exclude-libs,ALL)
