/* Compiled kernels of geomech.se2 (optional: geomech falls back to numpy without them).
 *
 * adjoint_rows(p, out): the adjoint matrices, written row by row.
 *
 * exp_rows and log_rows finish SE2.exp and SE2.log in one pass once numpy has evaluated the
 * tangents (numpy's SIMD tan beats libm's); each repeats se2._exp_block / se2._log_block
 * operation for operation, so that both paths agree to the bit.
 *
 * compose(p1, p2, out): out = p1 * p2 for SE(2) elements stored as rows (c, s, x, y)
 * (c = cos theta, s = sin theta), paper eqs. (12)-(16):
 *
 *     c = c1 c2 - s1 s2,   s = c1 s2 + s1 c2,
 *     x = (c1 x2 - s1 y2) + x1,   y = (c1 y2 + s1 x2) + y1.
 *
 * numpy's path (se2._compose_kernel) reads (c, s) and (x, y) as complex numbers and computes
 * the same products in three ufunc passes; this kernel reads and writes each element once.
 * It evaluates each complex product as numpy does, re = fma(ar, br, -(ai bi)),
 * im = fma(ar, bi, ai br), where the CPU has FMA (numpy's SIMD loops use it there), and with
 * plain products elsewhere, so both paths agree to the last bit on such machines and to an
 * ulp on others (tests/test_fast_paths.py).
 *
 * The arguments are C-contiguous float64 buffers (numpy arrays) of the sizes each kernel
 * names for one n; out must not overlap the inputs. The loops run without the GIL, so
 * geomech's thread pool (se2._for_blocks) can run several blocks at once.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define GEOMECH_FMA_DISPATCH 1
#endif

#define COMPOSE_BODY(MUL_SUB, MUL_ADD)                                          \
    for (Py_ssize_t i = 0; i < n; i++) {                                        \
        const double *p = a + 4 * i, *q = b + 4 * i;                            \
        double *o = out + 4 * i;                                                \
        const double c1 = p[0], s1 = p[1], x1 = p[2], y1 = p[3];                \
        const double c2 = q[0], s2 = q[1], x2 = q[2], y2 = q[3];                \
        o[0] = MUL_SUB(c1, c2, s1, s2);                                         \
        o[1] = MUL_ADD(c1, s2, s1, c2);                                         \
        o[2] = MUL_SUB(c1, x2, s1, y2) + x1;                                    \
        o[3] = MUL_ADD(c1, y2, s1, x2) + y1;                                    \
    }

/* a*b - c*d and a*b + c*d, rounded as numpy's complex product rounds them */
#define PLAIN_SUB(a, b, c, d) ((a) * (b) - (c) * (d))
#define PLAIN_ADD(a, b, c, d) ((a) * (b) + (c) * (d))
#define FUSED_SUB(a, b, c, d) __builtin_fma((a), (b), -((c) * (d)))
#define FUSED_ADD(a, b, c, d) __builtin_fma((a), (b), (c) * (d))

static void compose_plain(const double *restrict a, const double *restrict b,
                          double *restrict out, Py_ssize_t n)
{
    COMPOSE_BODY(PLAIN_SUB, PLAIN_ADD)
}

#ifdef GEOMECH_FMA_DISPATCH
__attribute__((target("fma"))) static void compose_fused(const double *restrict a, const double *restrict b,
                                                         double *restrict out, Py_ssize_t n)
{
    COMPOSE_BODY(FUSED_SUB, FUSED_ADD)
}
#endif

static int uses_fma = 0;

static int
get_doubles(PyObject *obj, Py_buffer *view, int writable, const char *fname, const char *name)
{
    int flags = PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj, view, flags) < 0) {
        PyErr_Format(PyExc_TypeError,
                     "%s: argument '%s' must be a C-contiguous%s float64 array", fname, name,
                     writable ? ", writable" : "");
        return -1;
    }
    const char *f = view->format;
    if (view->itemsize != 8 || f == NULL || !(strcmp(f, "d") == 0 || strcmp(f, "<d") == 0 || strcmp(f, "=d") == 0)) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_TypeError, "%s: argument '%s' must hold float64 values (format 'd'), got '%s'",
                     fname, name, f == NULL ? "?" : f);
        return -1;
    }
    return 0;
}

static void
release(Py_buffer v[], int count)
{
    for (int j = 0; j < count; j++)
        PyBuffer_Release(&v[j]);
}

/* The buffers of a kernel call: count - 1 inputs and a writable output (the last), of sizes
 * k[j] n float64 values for one n; the output must not overlap an input. Returns n, or -1
 * with an exception set (the buffers then released). */
static Py_ssize_t
get_buffers(PyObject *const o[], int count, const char *fname, const char *const names[], const Py_ssize_t k[],
            Py_buffer v[])
{
    for (int j = 0; j < count; j++) {
        if (get_doubles(o[j], &v[j], j == count - 1, fname, names[j]) < 0) {
            release(v, j);
            return -1;
        }
    }
    const Py_ssize_t n = v[0].len / 8 / k[0];
    int sizes_ok = 1;
    for (int j = 0; j < count; j++)
        sizes_ok &= v[j].len / 8 == k[j] * n;
    const char *out = v[count - 1].buf;
    const Py_ssize_t out_len = v[count - 1].len;
    int overlap = 0;
    for (int j = 0; j < count - 1; j++)
        overlap |= out < (const char *)v[j].buf + v[j].len && (const char *)v[j].buf < out + out_len;
    if (!sizes_ok) {
        char want[160] = "", got[160] = "";
        for (int j = 0; j < count; j++) {
            const char *sep = j == 0 ? "" : (j == count - 1 ? " and " : ", ");
            snprintf(want + strlen(want), sizeof want - strlen(want), "%s'%s' %zd n", sep, names[j], k[j]);
            snprintf(got + strlen(got), sizeof got - strlen(got), "%s%zd", sep, v[j].len / 8);
        }
        PyErr_Format(PyExc_ValueError, "%s: arguments %s must hold that many float64 values for one n; got %s values",
                     fname, want, got);
    }
    else if (overlap)
        PyErr_Format(PyExc_ValueError, "%s: argument '%s' must not overlap the inputs", fname, names[count - 1]);
    else
        return n;
    release(v, count);
    return -1;
}

/* Parse a kernel call's arguments with the PyArg_ParseTuple format fmt ("OO", "OOO" or
 * "OOOd", then ":name"): count buffers as get_buffers takes them, and the threshold *small
 * where fmt has a "d". Returns n, or -1 with an exception set. */
static Py_ssize_t
parse_kernel_args(PyObject *args, const char *fmt, int count, const char *const names[], const Py_ssize_t k[],
                  Py_buffer v[], double *small)
{
    PyObject *o[3] = {NULL, NULL, NULL};
    if (!PyArg_ParseTuple(args, fmt, &o[0], &o[1], &o[2], small))
        return -1;
    return get_buffers(o, count, strchr(fmt, ':') + 1, names, k, v);
}

static PyObject *
compose(PyObject *Py_UNUSED(self), PyObject *args)
{
    static const char *const names[3] = {"p1", "p2", "out"};
    static const Py_ssize_t k[3] = {4, 4, 4};
    Py_buffer v[3];
    const Py_ssize_t n = parse_kernel_args(args, "OOO:compose", 3, names, k, v, NULL);
    if (n < 0)
        return NULL;
    const double *a = v[0].buf, *b = v[1].buf;
    double *out = v[2].buf;
    Py_BEGIN_ALLOW_THREADS
#ifdef GEOMECH_FMA_DISPATCH
    if (uses_fma)
        compose_fused(a, b, out, n);
    else
#endif
        compose_plain(a, b, out, n);
    Py_END_ALLOW_THREADS
    release(v, 3);
    Py_RETURN_NONE;
}

/* exp_rows(xi, t, out, small): the rest of se2._exp_block once numpy has computed
 * t = tan(w/2) (its SIMD tan is far faster than libm's). For rows xi = (vx, vy, w):
 *     d = t t + 1,  c = (1 - t)(t + 1)/d,  s = 2t/d,
 *     sinc = s/w (its Taylor series 1 - w^2/6 + w^4/120 for |w| < small),
 *     x = (vx - t vy) sinc,  y = (t vx + vy) sinc,
 * each operation rounded as numpy's ufuncs round it, in the same order (equal to the bit). */
static PyObject *
exp_rows(PyObject *Py_UNUSED(self), PyObject *args)
{
    static const char *const names[3] = {"xi", "t", "out"};
    static const Py_ssize_t k[3] = {3, 1, 4};
    double small;
    Py_buffer v[3];
    const Py_ssize_t n = parse_kernel_args(args, "OOOd:exp_rows", 3, names, k, v, &small);
    if (n < 0)
        return NULL;
    const double *xi = v[0].buf, *tt = v[1].buf;
    double *out = v[2].buf;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t i = 0; i < n; i++) {
        const double vx = xi[3 * i], vy = xi[3 * i + 1], w = xi[3 * i + 2], t = tt[i];
        const double d = t * t + 1.0;
        const double c = (1.0 - t) * (t + 1.0) / d;
        const double s = t * 2.0 / d;
        double sinc;
        if (fabs(w) < small) {
            const double w2 = w * w;
            sinc = 1.0 - w2 / 6.0 + w2 * w2 / 120.0;
        }
        else
            sinc = s / w;
        double *o = out + 4 * i;
        o[0] = c;
        o[1] = s;
        o[2] = (vx - t * vy) * sinc;
        o[3] = (t * vx + vy) * sinc;
    }
    Py_END_ALLOW_THREADS
    release(v, 3);
    Py_RETURN_NONE;
}

/* log_rows(p, a, out, small): the rest of se2._log_block once numpy has written
 * theta = atan2(s, c) in (-pi, pi] into out[:, 2] and a = tan(theta/2). For rows
 * p = (c, s, x, y), with b = theta/2:
 *     a = b/tan(b) (its Taylor series 1 - theta^2/12 - theta^4/720 for |theta| < small),
 *     vx = a x + b y,  vy = a y - b x,
 * rounded as numpy's ufuncs round them, in the same order (equal to the bit). */
static PyObject *
log_rows(PyObject *Py_UNUSED(self), PyObject *args)
{
    static const char *const names[3] = {"p", "a", "out"};
    static const Py_ssize_t k[3] = {4, 1, 3};
    double small;
    Py_buffer v[3];
    const Py_ssize_t n = parse_kernel_args(args, "OOOd:log_rows", 3, names, k, v, &small);
    if (n < 0)
        return NULL;
    const double *p = v[0].buf, *aa = v[1].buf;
    double *out = v[2].buf;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t i = 0; i < n; i++) {
        const double x = p[4 * i + 2], y = p[4 * i + 3];
        double *o = out + 3 * i;
        const double theta = o[2], b = theta * 0.5;
        double a;
        if (fabs(theta) < small) {
            const double t2 = theta * theta;
            a = 1.0 - t2 / 12.0 - t2 * t2 / 720.0;
        }
        else
            a = b / aa[i];
        o[0] = a * x + b * y;
        o[1] = a * y - b * x;
    }
    Py_END_ALLOW_THREADS
    release(v, 3);
    Py_RETURN_NONE;
}

/* adjoint_rows(p, out): Ad_g = [[c, -s, y], [s, c, -x], [0, 0, 1]] (paper eq. (94)) of the
 * rows p = (c, s, x, y), into the C-contiguous out of shape (n, 3, 3). */
static PyObject *
adjoint_rows(PyObject *Py_UNUSED(self), PyObject *args)
{
    static const char *const names[2] = {"p", "out"};
    static const Py_ssize_t k[2] = {4, 9};
    Py_buffer v[2];
    const Py_ssize_t n = parse_kernel_args(args, "OO:adjoint_rows", 2, names, k, v, NULL);
    if (n < 0)
        return NULL;
    const double *p = v[0].buf;
    double *out = v[1].buf;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t i = 0; i < n; i++) {
        const double c = p[4 * i], s = p[4 * i + 1], x = p[4 * i + 2], y = p[4 * i + 3];
        double *m = out + 9 * i;
        m[0] = c;   m[1] = -s;  m[2] = y;
        m[3] = s;   m[4] = c;   m[5] = -x;
        m[6] = 0.0; m[7] = 0.0; m[8] = 1.0;
    }
    Py_END_ALLOW_THREADS
    release(v, 2);
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"adjoint_rows", adjoint_rows, METH_VARARGS,
     "adjoint_rows(p, out): the adjoint matrices of the rows p (n, 4), into the C-contiguous out (n, 3, 3). "
     "Runs without the GIL."},
    {"compose", compose, METH_VARARGS,
     "compose(p1, p2, out): out = p1 * p2 for SE(2) rows (c, s, x, y); C-contiguous float64 buffers of one "
     "length 4n, out not overlapping the inputs. Runs without the GIL."},
    {"exp_rows", exp_rows, METH_VARARGS,
     "exp_rows(xi, t, out, small): SE2.exp of the rows xi (n, 3) given t = tan(w/2) (n,), into out (n, 4). "
     "Runs without the GIL."},
    {"log_rows", log_rows, METH_VARARGS,
     "log_rows(p, a, out, small): SE2.log of the rows p (n, 4) given theta in out[:, 2] and a = tan(theta/2) (n,), "
     "into out (n, 3). Runs without the GIL."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "geomech._kernels",
    "Compiled kernels of geomech.se2 (optional; numpy is the fallback). FMA: whether the products are fused.",
    -1, methods, NULL, NULL, NULL, NULL,
};

PyMODINIT_FUNC
PyInit__kernels(void)
{
#ifdef GEOMECH_FMA_DISPATCH
    __builtin_cpu_init();
    uses_fma = __builtin_cpu_supports("fma") ? 1 : 0;
#endif
    PyObject *m = PyModule_Create(&module);
    if (m == NULL)
        return NULL;
    if (PyModule_AddIntConstant(m, "FMA", uses_fma) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
