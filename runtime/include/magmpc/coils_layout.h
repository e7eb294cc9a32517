/*
 * magmpc runtime: what a generated coil-mapping header needs from the runtime, independent of precision —
 * the outcome codes, the row layout of the actuation matrix and the workspace as a field list.
 */
#ifndef MAGMPC_COILS_LAYOUT_H
#define MAGMPC_COILS_LAYOUT_H

/* ABI version of the coil runtime's instantiation interface; generated headers check it. */
#define MAGMPC_COILS_ABI 1

/* Outcome of a mapping call (the generated <PREFIX>_* status values are these). */
#define MAGMPC_COILS_OK 0                /* the request is produced exactly */
#define MAGMPC_COILS_SATURATED 1         /* the request was scaled down (direction kept) to fit the limits */
#define MAGMPC_COILS_OUTSIDE_WORKSPACE 2 /* position outside the calibrated workspace: currents ramp to zero */
#define MAGMPC_COILS_BAD_INPUT 3         /* NaN/Inf or a null pointer: currents ramp to zero */
#define MAGMPC_COILS_SINGULAR 4          /* the actuation matrix has lost rank here: currents ramp to zero */

/* Rows of the actuation matrix A(p): field, then the 5 independent gradient entries. */
#define MAGMPC_COILS_FIELD_ROWS 3
#define MAGMPC_COILS_GRADIENT_ROWS 5
#define MAGMPC_COILS_ROWS 8
#define MAGMPC_COILS_ROW_BX 0
#define MAGMPC_COILS_ROW_BY 1
#define MAGMPC_COILS_ROW_BZ 2
#define MAGMPC_COILS_ROW_DXBX 3 /* ∂Bx/∂x */
#define MAGMPC_COILS_ROW_DYBX 4 /* ∂Bx/∂y */
#define MAGMPC_COILS_ROW_DZBX 5 /* ∂Bx/∂z */
#define MAGMPC_COILS_ROW_DYBY 6 /* ∂By/∂y */
#define MAGMPC_COILS_ROW_DZBY 7 /* ∂By/∂z */

/*
 * The mapping's storage. NT is the number of terms of the field model's polynomial basis (1 for the
 * dipole model, which needs no basis scratch).
 */
#define MAGMPC_COILS_FIELDS(real, NC, NT)                                                                  \
    real currents[NC]; /* the last currents handed out [A]: where a fault ramp starts */                 \
    real phase;        /* rolling-field phase φ [rad], in [0, 2π), continuous across calls */            \
    real basis[4][NT]; /* field-model basis and its x, y, z derivatives at the last position (scratch) */ \
    real A[MAGMPC_COILS_ROWS][NC]; /* actuation matrix at the last position [T/A; T/(m·A)] */              \
    real M[MAGMPC_COILS_ROWS][NC]; /* Q of the mapping rows' LQ factorisation (scratch) */              \
    real gram[MAGMPC_COILS_ROWS][MAGMPC_COILS_ROWS]; /* L of that factorisation (scratch) */             \
    real trial[NC];    /* currents of a scale being tried (scratch) */                                    \
    unsigned char fixed[NC]; /* coils held at a limit by the redistribution (scratch) */

#endif /* MAGMPC_COILS_LAYOUT_H */
