# SPDX-License-Identifier: BSD-3-Clause
# clang only: the deck parser under libFuzzer with AddressSanitizer and UBSan (ci/test runs it for
# a bounded time, seeded with the scene decks).
add_executable(deck_fuzzer deck_fuzzer.cpp ${PROJECT_SOURCE_DIR}/src/Deck.cpp)
target_include_directories(deck_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(deck_fuzzer SYSTEM PRIVATE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_compile_options(deck_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
target_link_options(deck_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(deck_fuzzer PRIVATE ${TeuchosParameterList_LIBRARIES} ${TeuchosParser_LIBRARIES} ${TeuchosCore_LIBRARIES} MPI::MPI_CXX)
