# Layers in dependency order (DESIGN.md). A layer folder joins the build once it has a CMakeLists.txt.
foreach(layer base lp lang model model/build model/io solve solve/pomdp strategy logic scenario plan formats report)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
