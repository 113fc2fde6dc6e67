add_library(recur_test_support STATIC support/recur_test.cpp)
target_include_directories(recur_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(recur_test_support PUBLIC GTest::gtest recur_base)
target_compile_definitions(recur_test_support PUBLIC
  RECUR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RECUR_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

# Unit tests mirror src/recur/<layer>; a folder joins once it has a CMakeLists.txt.
foreach(layer base lp lang model model_build solve pomdp strategy logic logic_ltl scenario scenario_exact scenario_pipeline plan formats report cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${layer}/CMakeLists.txt)
    add_subdirectory(unit/${layer})
  endif()
endforeach()
foreach(dir cli regression corpus fuzz random bad_input)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
