# idl/: the topic types, the one contract between the processes. Both
# vendors' code generators compile the same IDL at build time, into the build
# tree only (nothing generated is committed):
#   mpcg_idl_cyclone  - Cyclone DDS idlc, C       (include "mpcg_idl/cyclone/mpcg.h", ".../ros2.h")
#   mpcg_idl_fastdds  - Fast DDS fastddsgen, C++  (include "mpcg_idl/fastdds/mpcg.h", ".../ros2.h")
# Only services/dds uses these; everything else sees the plain mirrors in
# mpcg/dds/messages.hpp.

# The vendors' imported targets are used from services/dds and tests/dds too.
set(CMAKE_FIND_PACKAGE_TARGETS_GLOBAL ON)
find_package(CycloneDDS 0.10 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(MPCG_IDLC idlc REQUIRED)
find_program(MPCG_FASTDDSGEN fastddsgen REQUIRED)

# mpcg.idl: the native topics; ros2.idl: the ROS 2 messages of the ROS 2
# profile (docs/ros2.md).
set(MPCG_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/mpcg.idl ${CMAKE_CURRENT_SOURCE_DIR}/ros2.idl)

set(gen_include ${CMAKE_CURRENT_BINARY_DIR}/include)
set(cyclone_dir ${gen_include}/mpcg_idl/cyclone)
set(fastdds_dir ${gen_include}/mpcg_idl/fastdds)
set(fastddsgen_tmp ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_tmp)

set(cyclone_sources "")
set(fastdds_sources "")
foreach(idl ${MPCG_IDL_FILES})
  get_filename_component(name ${idl} NAME_WE)

  # Final extensibility is the IDL's own annotation; -x final only makes the
  # default explicit (XCDR1 on the wire, which Fast DDS 2.9 speaks).
  add_custom_command(
    OUTPUT ${cyclone_dir}/${name}.c ${cyclone_dir}/${name}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${cyclone_dir}
    COMMAND ${MPCG_IDLC} -x final -o ${cyclone_dir} ${idl}
    DEPENDS ${idl}
    COMMENT "idlc: ${name}.idl -> C (Cyclone DDS)"
    VERBATIM)
  list(APPEND cyclone_sources ${cyclone_dir}/${name}.c)

  # Plain fastddsgen type names (module::Type, the same as idlc's); no
  # -typeros2, no -typeobject (docs/interop.md).
  add_custom_command(
    OUTPUT ${fastdds_dir}/${name}.cxx ${fastdds_dir}/${name}.h
           ${fastdds_dir}/${name}PubSubTypes.cxx ${fastdds_dir}/${name}PubSubTypes.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${fastdds_dir} ${fastddsgen_tmp}
    COMMAND ${MPCG_FASTDDSGEN} -replace -t ${fastddsgen_tmp} -d ${fastdds_dir} ${idl}
    DEPENDS ${idl}
    COMMENT "fastddsgen: ${name}.idl -> C++ (Fast DDS)"
    VERBATIM)
  list(APPEND fastdds_sources ${fastdds_dir}/${name}.cxx ${fastdds_dir}/${name}PubSubTypes.cxx)
endforeach()

# Generated code is compiled without the project's warning set, and its
# headers are system headers to the code that includes them.
add_library(mpcg_idl_cyclone STATIC ${cyclone_sources})
target_include_directories(mpcg_idl_cyclone SYSTEM PUBLIC ${gen_include})
target_link_libraries(mpcg_idl_cyclone PUBLIC CycloneDDS::ddsc)
set_target_properties(mpcg_idl_cyclone PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(mpcg_idl_fastdds STATIC ${fastdds_sources})
target_include_directories(mpcg_idl_fastdds SYSTEM PUBLIC ${gen_include})
target_link_libraries(mpcg_idl_fastdds PUBLIC fastrtps fastcdr)
set_target_properties(mpcg_idl_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)
