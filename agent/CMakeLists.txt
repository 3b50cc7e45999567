# agent/: the player's libraries (world model, formations, skills, predictor, decision) and apps.
# Every agent/<sub>/ folder with a CMakeLists.txt is added, so helpers can add folders independently.
file(GLOB agent_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT agent_dirs)
foreach(dir ${agent_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
