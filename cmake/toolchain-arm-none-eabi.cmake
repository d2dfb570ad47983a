# Cross toolchain for the STM32F103 boards (Cortex-M3, no FPU): Debian's
# arm-none-eabi-gcc 12 with newlib-nano. Used by the "firmware-arm" preset
# (COOPNAV_BUILD_HOST=OFF: only protocols/, shared/ and firmware/ are built).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_CROSSCOMPILING ON)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "objcopy for .bin/.hex")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size for the text/data/bss report")

# Executables cannot run here: test the compiler with a static library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(COOPNAV_ARM_CPU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
# Freestanding C++: no exceptions, no RTTI, no thread-safe statics (no
# threads), every function and object in its own section for --gc-sections.
set(CMAKE_C_FLAGS_INIT "${COOPNAV_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${COOPNAV_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${COOPNAV_ARM_CPU_FLAGS}")
# newlib-nano for memcpy/memset and libm; no crt0 (our startup), no syscalls.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${COOPNAV_ARM_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
