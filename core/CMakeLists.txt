# core/: the soccer-server model shared by the server, the agents, learning and tools.
foreach(lib base geom model protocol sim net nn logio cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
