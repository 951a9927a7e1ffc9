# SPDX-License-Identifier: BSD-3-Clause
add_executable(isph isph.cpp Scenes.cpp OperatorsScene.cpp FlowScene.cpp WallScenes.cpp)
target_include_directories(isph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isph PRIVATE isph_core)
