add_subdirectory(service)  # LowLevelService: references in, actuator commands out
add_subdirectory(app)      # the low_level_controller process
