/* The FMI 2.0 Model Exchange runtime of every FMU that Gearspace writes: the same C for every model.

   The fmu export (gearspace/export/fmu.py) writes the model's part, gearspace_model.h: its GUID, the number of
   states NX, inputs NU, outputs NY and tunable parameters NP, the parameters' start values P_START[NP] and
   matrices(p, A, B, C, D), which sets the matrices of x' = A x + B u, y = C x + D u from the parameters p (only
   the entries that are not zero: the others stay as reset() leaves them). In the FMU's
   sources/<modelIdentifier>.c that header is written in place of its #include, so that the source is one file.

   Value references: the states x (0 ... NX-1), their derivatives, the inputs u, the outputs y, the parameters p.
   The Co-Simulation functions are stubs answering fmi2Error (the modelDescription.xml has no CoSimulation
   element), so that every function of fmi2Functions.h exists. */

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

/* an array of at least one element: C has no arrays of size 0 */
#define DIM(n) ((n) > 0 ? (n) : 1)

#include "gearspace_model.h"

#define VR_DER (NX)
#define VR_U (2 * NX)
#define VR_Y (2 * NX + NU)
#define VR_P (2 * NX + NU + NY)
#define N_VR (2 * NX + NU + NY + NP)

typedef struct {
    fmi2CallbackFunctions cb;
    char *name;
    fmi2Real time;
    fmi2Real x[DIM(NX)], u[DIM(NU)], p[DIM(NP)];
    fmi2Real A[DIM(NX)][DIM(NX)], B[DIM(NX)][DIM(NU)], C[DIM(NY)][DIM(NX)], D[DIM(NY)][DIM(NU)];
} Instance;

static fmi2Real derivative(const Instance *m, int i) {
    fmi2Real s = 0;
    for (int j = 0; j < NX; j++) s += m->A[i][j] * m->x[j];
    for (int j = 0; j < NU; j++) s += m->B[i][j] * m->u[j];
    return s;
}

static fmi2Real output(const Instance *m, int i) {
    fmi2Real s = 0;
    for (int j = 0; j < NX; j++) s += m->C[i][j] * m->x[j];
    for (int j = 0; j < NU; j++) s += m->D[i][j] * m->u[j];
    return s;
}

static void reset(Instance *m) {
    m->time = 0;
    memset(m->x, 0, sizeof m->x);
    memset(m->u, 0, sizeof m->u);
    memset(m->p, 0, sizeof m->p);
#if NP > 0
    memcpy(m->p, P_START, sizeof P_START);
#endif
    memset(m->A, 0, sizeof m->A);
    memset(m->B, 0, sizeof m->B);
    memset(m->C, 0, sizeof m->C);
    memset(m->D, 0, sizeof m->D);
    matrices(m->p, m->A, m->B, m->C, m->D);
}

static void fail(Instance *m, const char *message) {
    if (m && m->cb.logger) m->cb.logger(m->cb.componentEnvironment, m->name, fmi2Error, "error", message);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String categories[]) {
    (void)c; (void)on; (void)n; (void)categories;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
    (void)fmuResourceLocation; (void)visible; (void)loggingOn;
    if (!functions || !functions->allocateMemory || !functions->freeMemory) return NULL;
    if (fmuType != fmi2ModelExchange) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "error",
                              "This FMU supports Model Exchange only.");
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, GUID) != 0) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "error",
                              "The GUID does not match the modelDescription.xml's.");
        return NULL;
    }
    Instance *m = (Instance *)functions->allocateMemory(1, sizeof(Instance));
    if (!m) return NULL;
    m->cb = *functions;
    const char *name = instanceName ? instanceName : "";
    m->name = (char *)functions->allocateMemory(strlen(name) + 1, 1);
    if (!m->name) { functions->freeMemory(m); return NULL; }
    strcpy(m->name, name);
    reset(m);
    return m;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *m = (Instance *)c;
    if (!m) return;
    fmi2CallbackFreeMemory release = m->cb.freeMemory;
    release(m->name);
    release(m);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    if (!c) return fmi2Error;
    ((Instance *)c)->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }
fmi2Status fmi2Terminate(fmi2Component c) { return c ? fmi2OK : fmi2Error; }

fmi2Status fmi2Reset(fmi2Component c) {
    if (!c) return fmi2Error;
    reset((Instance *)c);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Instance *m = (Instance *)c;
    if (!m) return fmi2Error;
    for (size_t k = 0; k < nvr; k++) {
        fmi2ValueReference r = vr[k];
        if (r < VR_DER) value[k] = m->x[r];
        else if (r < VR_U) value[k] = derivative(m, (int)(r - VR_DER));
        else if (r < VR_Y) value[k] = m->u[r - VR_U];
        else if (r < VR_P) value[k] = output(m, (int)(r - VR_Y));
        else if (r < N_VR) value[k] = m->p[r - VR_P];
        else { fail(m, "fmi2GetReal: unknown value reference"); return fmi2Error; }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Instance *m = (Instance *)c;
    if (!m) return fmi2Error;
    int changed = 0;
    for (size_t k = 0; k < nvr; k++) {
        fmi2ValueReference r = vr[k];
        if (r < VR_DER) m->x[r] = value[k];
        else if (r >= VR_U && r < VR_Y) m->u[r - VR_U] = value[k];
        else if (r >= VR_P && r < N_VR) { m->p[r - VR_P] = value[k]; changed = 1; }
        else { fail(m, "fmi2SetReal: not a state, input or parameter"); return fmi2Error; }
    }
    if (changed) matrices(m->p, m->A, m->B, m->C, m->D);
    return fmi2OK;
}

static fmi2Status none(fmi2Component c, size_t nvr) {
    if (nvr == 0) return fmi2OK;
    fail((Instance *)c, "This FMU has only Real variables.");
    return fmi2Error;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    (void)vr; (void)value; return none(c, nvr);
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    (void)vr; (void)value; return none(c, nvr);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    (void)vr; (void)value; return none(c, nvr);
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    (void)vr; (void)value; return none(c, nvr);
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    (void)vr; (void)value; return none(c, nvr);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    (void)vr; (void)value; return none(c, nvr);
}

/* canGetAndSetFMUstate and canSerializeFMUstate are false, and so is providesDirectionalDerivative */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *size) {
    (void)c; (void)s; (void)size; return fmi2Error;
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte data[], size_t size) {
    (void)c; (void)s; (void)data; (void)size; return fmi2Error;
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte data[], size_t size, fmi2FMUstate *s) {
    (void)c; (void)data; (void)size; (void)s; return fmi2Error;
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference k[], size_t nk, const fmi2Real dk[],
                                        fmi2Real du[]) {
    (void)c; (void)u; (void)nu; (void)k; (void)nk; (void)dk; (void)du; return fmi2Error;
}

fmi2Status fmi2EnterEventMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    if (!c || !info) return fmi2Error;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { return c ? fmi2OK : fmi2Error; }

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation) {
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!c) return fmi2Error;
    if (enterEventMode) *enterEventMode = fmi2False;
    if (terminateSimulation) *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    if (!c) return fmi2Error;
    ((Instance *)c)->time = time;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    Instance *m = (Instance *)c;
    if (!m || nx != NX) return fmi2Error;
    for (size_t i = 0; i < nx; i++) m->x[i] = x[i];
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
    Instance *m = (Instance *)c;
    if (!m || nx != NX) return fmi2Error;
    for (size_t i = 0; i < nx; i++) derivatives[i] = derivative(m, (int)i);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni) {
    (void)eventIndicators;
    return c && ni == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Instance *m = (Instance *)c;
    if (!m || nx != NX) return fmi2Error;
    for (size_t i = 0; i < nx; i++) x[i] = m->x[i];
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
    if (!c || nx != NX) return fmi2Error;
    for (size_t i = 0; i < nx; i++) x_nominal[i] = 1;
    return fmi2OK;
}

/* Co-Simulation: not supported (the modelDescription.xml has no CoSimulation element) */
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    (void)c; (void)vr; (void)nvr; (void)order; (void)value; return fmi2Error;
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    (void)c; (void)vr; (void)nvr; (void)order; (void)value; return fmi2Error;
}
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    (void)c; (void)t; (void)h; (void)noSetFMUStatePriorToCurrentPoint; return fmi2Error;
}
fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)c; (void)s; (void)value; return fmi2Error;
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    (void)c; (void)s; (void)value; return fmi2Error;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)c; (void)s; (void)value; return fmi2Error;
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    (void)c; (void)s; (void)value; return fmi2Error;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)c; (void)s; (void)value; return fmi2Error;
}
