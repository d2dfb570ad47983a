/* STM32F103x8 application image (64 KiB flash, 20 KiB SRAM), for coopnav.
 *
 * Flash map:
 *   0x0800 0000  8 KiB   BOOTLOADER  the CAN bootloader (firmware/bootloader/stm32f1)
 *   0x0800 2000 54 KiB   FLASH       this application: vector table, identity record, code, constants
 *   0x0800 F800  1 KiB   METADATA    the bootloader's record of this image (length, CRC-32), written last
 *   0x0800 FC00  1 KiB   CONFIG      the board's configuration record (one erase page)
 * The top 16 bytes of RAM are the bootloader's "enter the bootloader" flag.
 * The build fails when .text + .data do not fit FLASH or .data + .bss + the
 * stack reserve do not fit RAM (the linker's region checks, plus
 * cmake/check_image.cmake for the report). No heap: there is no .heap section
 * and no _sbrk; a link that pulls malloc in is rejected by that check. */
MEMORY
{
  BOOTLOADER (rx) : ORIGIN = 0x08000000, LENGTH = 8K
  FLASH (rx)      : ORIGIN = 0x08002000, LENGTH = 54K
  METADATA (r)    : ORIGIN = 0x0800F800, LENGTH = 1K
  CONFIG (r)      : ORIGIN = 0x0800FC00, LENGTH = 1K
  RAM (rwx)       : ORIGIN = 0x20000000, LENGTH = 20K - 16
}

_stack_size = 2K;
_estack = ORIGIN(RAM) + LENGTH(RAM);
_config_start = ORIGIN(CONFIG);
_config_size = LENGTH(CONFIG);
_app_start = ORIGIN(FLASH);

ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector : ALIGN(512)
  {
    KEEP(*(.isr_vector))
    . = ALIGN(4);
    KEEP(*(.app_identity))
  } > FLASH

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx :
  {
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
  } > FLASH

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  _sidata = LOADADDR(.data);
  .data :
  {
    . = ALIGN(4);
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  /* The stack reserve: the link fails if it does not fit after .bss. */
  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    . = . + _stack_size;
  } > RAM

  /DISCARD/ :
  {
    *(.ARM.attributes)
    *(.comment)
  }
}
