# rookie::sanitizers: address and undefined-behaviour sanitizers when ROOKIE_SANITIZE is ON,
# the thread sanitizer when ROOKIE_TSAN is ON (the two cannot be combined).
# Every target links it PUBLIC so that executables and libraries agree.
add_library(rookie_sanitizers INTERFACE)
add_library(rookie::sanitizers ALIAS rookie_sanitizers)
if(ROOKIE_SANITIZE)
  target_compile_options(rookie_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(rookie_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
option(ROOKIE_TSAN "Build with -fsanitize=thread" OFF)
if(ROOKIE_TSAN)
  target_compile_options(rookie_sanitizers INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(rookie_sanitizers INTERFACE -fsanitize=thread)
endif()
