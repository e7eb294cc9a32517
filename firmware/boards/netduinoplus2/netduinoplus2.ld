/* STM32F405 (QEMU netduinoplus2): 1 MiB flash, and 128 KiB of the SRAM (QEMU models 192 KiB; the
   board budget is 128 KiB, so the image must fit in it). */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

ENTRY(magmpc_reset_handler)

_stack_top = ORIGIN(RAM) + LENGTH(RAM);
/* Stack reserved at the top of RAM; the link fails if .data + .bss leave less than this. */
_stack_size = 8K;

SECTIONS
{
    .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
    .text : { *(.text*) *(.glue_7) *(.glue_7t) *(.eh_frame) KEEP(*(.init)) KEEP(*(.fini)) } > FLASH
    .rodata : { . = ALIGN(4); *(.rodata*) . = ALIGN(4); } > FLASH
    .ARM.exidx : { *(.ARM.exidx*) } > FLASH
    _data_load = LOADADDR(.data);
    .data : { . = ALIGN(4); _data_start = .; *(.data*) . = ALIGN(4); _data_end = .; } > RAM AT > FLASH
    .bss (NOLOAD) : { . = ALIGN(4); _bss_start = .; *(.bss*) *(COMMON) . = ALIGN(4); _bss_end = .; } > RAM
    ASSERT(_bss_end + _stack_size <= _stack_top, "RAM overflow: .data + .bss + stack exceed 128 KiB")
}
