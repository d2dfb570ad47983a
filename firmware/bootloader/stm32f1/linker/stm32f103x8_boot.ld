/* STM32F103x8 bootloader image (docs/firmware.md, "Bootloader").
 *
 * Flash map (the boards' whole 64 KiB):
 *   0x0800 0000  8 KiB   BOOT      this image, written once over SWD (tools/flash)
 *   0x0800 2000 54 KiB   APP       the application, written by the bootloader over CAN
 *   0x0800 F800  1 KiB   METADATA  the record that makes the application valid (written last)
 *   0x0800 FC00  1 KiB   CONFIG    the application's configuration page
 * The bootloader erases and programs only APP and METADATA (its Flash driver
 * refuses anything else), never its own pages or CONFIG.
 * RAM: the top 16 bytes hold the "enter the bootloader" flag the application
 * sets before its reset; neither image's stack reaches them. No heap. */
MEMORY
{
  BOOT (rx)  : ORIGIN = 0x08000000, LENGTH = 8K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 20K - 16
}

_stack_size = 1K;
_estack = ORIGIN(RAM) + LENGTH(RAM);

ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector :
  {
    KEEP(*(.isr_vector))
  } > BOOT

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > BOOT

  .ARM.exidx :
  {
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
  } > BOOT

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > BOOT

  _sidata = LOADADDR(.data);
  .data :
  {
    . = ALIGN(4);
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > BOOT

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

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
