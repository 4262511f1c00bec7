add_subdirectory(service)  # GuidanceService: a fleet's guidance sessions, no middleware
add_subdirectory(app)      # the guidance_server process
