/*
 * The coil driver firmware for the netduinoplus2: the control application on the board's HAL. The 100 Hz
 * field tick runs in TIM3's interrupt; the main loop receives frames, replans and sends telemetry.
 */
#include "app.h"
#include "board_hal.h"

static magmpc_app app;

static void on_tick(void* arg) { magmpc_app_tick((magmpc_app*)arg); }

int main(void) {
    const magmpc_hal* hal = board_hal_init();
    magmpc_app_init(&app, hal);
    board_start_tick(on_tick, &app);
    for (;;) {
        magmpc_app_poll(&app);
        board_idle();
    }
}
