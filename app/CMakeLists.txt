# The sarbench command line: the only place that knows every command, and
# so the only target that links both experiments/ and analysis/.
add_executable(sarbench
  main.cpp
  analysis_commands.cpp
  trial_scenes.cpp
  debug_planners.cpp
)
target_link_libraries(sarbench PRIVATE sarbench_experiments sarbench_analysis CLI11::CLI11)
target_include_directories(sarbench PRIVATE ${CMAKE_SOURCE_DIR})
