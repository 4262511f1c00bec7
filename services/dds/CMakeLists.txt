# services/dds: the one vendor-neutral publish/subscribe interface
# (include/mpcg/dds/participant.hpp) and its two implementations, Cyclone DDS
# (src/cyclone_*) and Fast DDS (src/fastdds_*). Vendor types stay in src/.

# The plain message structs and their bound checks, without any middleware:
# the components that turn messages into work (guidance_server/service, ...)
# link only this, so their unit tests need no DDS.
add_library(mpcg_messages src/messages.cpp src/ros2_messages.cpp src/validate.cpp)
target_include_directories(mpcg_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_messages PUBLIC mpcg_guidance_settings mpcg_common)
mpcg_set_warnings(mpcg_messages)

add_library(mpcg_dds
  src/backend.cpp
  src/qos.cpp
  src/security.cpp
  src/vendor.cpp
  src/network.cpp
  src/rtps_ports.cpp
  src/local_udp_sockets.cpp
  src/cyclone_convert.cpp
  src/cyclone_participant.cpp
  src/fastdds_convert.cpp
  src/fastdds_participant.cpp)
target_include_directories(mpcg_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mpcg_dds
  PUBLIC mpcg_messages mpcg_common Threads::Threads
  PRIVATE mpcg_idl_cyclone mpcg_idl_fastdds)
mpcg_set_warnings(mpcg_dds)

# Cyclone's DDS Security plugins: Debian keeps them off the loader's path,
# in libddsc0debian/. Found here; security.cpp also looks in the usual places.
find_library(MPCG_CYCLONE_SECURITY_AUTH dds_security_auth PATH_SUFFIXES libddsc0debian)
if(MPCG_CYCLONE_SECURITY_AUTH)
  get_filename_component(mpcg_cyclone_security_dir "${MPCG_CYCLONE_SECURITY_AUTH}" DIRECTORY)
  target_compile_definitions(mpcg_dds PRIVATE
                             MPCG_CYCLONE_SECURITY_DIR="${mpcg_cyclone_security_dir}")
endif()
