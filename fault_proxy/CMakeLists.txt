add_subdirectory(service)  # FaultChannel: the faults, no middleware
add_subdirectory(app)      # the fault_proxy process
