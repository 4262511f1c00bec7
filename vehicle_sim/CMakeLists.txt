add_subdirectory(service)  # VehicleSimulator: the simulated vehicle, no middleware
add_subdirectory(app)      # the vehicle_sim process
