# The layering check (check_layering.cmake; docs/architecture.md): each library's #include lines against its
# PUBLIC and PRIVATE deps, the upward flow planner <- sim <- eval, nobody's include path in another library's src/,
# OpenCV and Box2D in their folders. The manifest lists what poplar_module recorded and every target's include
# directories; this folder is added last, after every target is defined.
function(collect_include_dirs dir out)
    set(result "")
    get_directory_property(targets DIRECTORY ${dir} BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
        get_target_property(type ${target} TYPE)
        if(type STREQUAL "INTERFACE_LIBRARY" OR type STREQUAL "UTILITY")
            continue()
        endif()
        get_target_property(include_dirs ${target} INCLUDE_DIRECTORIES)
        foreach(include_dir IN LISTS include_dirs)
            if(include_dir)
                list(APPEND result "${target}|${include_dir}")
            endif()
        endforeach()
    endforeach()
    get_directory_property(subdirs DIRECTORY ${dir} SUBDIRECTORIES)
    foreach(subdir IN LISTS subdirs)
        collect_include_dirs(${subdir} sub)
        list(APPEND result ${sub})
    endforeach()
    set(${out} ${result} PARENT_SCOPE)
endfunction()

get_property(modules GLOBAL PROPERTY POPLAR_MODULES)
set(manifest "set(POPLAR_LAYERING_ROOT \"${PROJECT_SOURCE_DIR}\")\nset(POPLAR_MODULES \"${modules}\")\n")
foreach(module IN LISTS modules)
    foreach(field DIR PUBLIC PRIVATE)
        get_property(value GLOBAL PROPERTY POPLAR_MODULE_${module}_${field})
        string(APPEND manifest "set(MODULE_${module}_${field} \"${value}\")\n")
    endforeach()
endforeach()
collect_include_dirs(${PROJECT_SOURCE_DIR} target_dirs)
string(APPEND manifest "set(POPLAR_TARGET_INCLUDE_DIRS \"${target_dirs}\")\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/manifest.cmake "${manifest}")

add_test(NAME "layering: every library includes only its declared deps"
         COMMAND ${CMAKE_COMMAND} -DMANIFEST=${CMAKE_CURRENT_BINARY_DIR}/manifest.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
# The check itself, on a made-up tree (fixture/) with one violation of each kind: it fails and reports exactly the
# lines of fixture/expected.txt.
add_test(NAME "layering: the check reports each kind of violation"
         COMMAND sh -c [=[! "$1" -DMANIFEST="$2/manifest.cmake" -DPOPLAR_LAYERING_ROOT="$2" -P "$3" > "$4" 2>&1 &&
                          grep '^layering: ' "$4" | diff "$2/expected.txt" -]=]
                 sh ${CMAKE_COMMAND} ${CMAKE_CURRENT_SOURCE_DIR}/fixture ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake
                 ${CMAKE_CURRENT_BINARY_DIR}/fixture-output.txt)
set_tests_properties("layering: every library includes only its declared deps"
                     "layering: the check reports each kind of violation" PROPERTIES LABELS layering)
