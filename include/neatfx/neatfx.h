/* neatfx runtime: a C API to load, play and breed evolved particle effects in a game.
 *
 * Plain C99 header (usable from C++), no OpenGL, no GUI, no global state. Two opaque handles:
 *   nfx_effect  an effect file in memory (class, settings, genome, lineage); immutable once made.
 *   nfx_system  a running instance of an effect at a position; owns its particles.
 *
 * Units. Positions and distances are world units (the editor shows a cell about 10 units
 * across), times are seconds, colours and alpha are 0..1, sizes are world units.
 *
 * Errors. Functions that can fail return an nfx_result. Those that take `char* err, size_t
 * err_size` write a NUL-terminated message there on failure (naming the problem, e.g.
 * "genome.connections[3].weight: not a finite number"; truncated to err_size - 1 bytes) and an
 * empty string on success; err may be NULL (then err_size is ignored). A NULL handle or out
 * pointer gives NFX_ERROR_ARGUMENT. No function ever lets a C++ exception escape.
 *
 * Threading. There is no shared mutable state between handles:
 *   - an nfx_effect may be used by any number of threads at once (every use reads it);
 *   - an nfx_system must be used by one thread at a time; different systems may be stepped and
 *     read on different threads at the same time, even systems made from the same effect.
 *   A system copies what it needs from its effect: the effect may be destroyed right after
 *   nfx_system_create.
 *
 * Determinism. The same effect and seed, stepped with the same dt sequence, gives bit-identical
 * read-backs on the same build, on any thread.
 *
 * Read-back protocol. Every nfx_system_read_* function takes a caller buffer and its capacity in
 * elements. With buf == NULL or capacity == 0 it writes nothing and returns the number of
 * elements needed now; otherwise it writes at most `capacity` elements (whole beams / quads /
 * trails only) and returns how many it wrote. Counts stay valid until the next step or reset.
 */
#ifndef NEATFX_NEATFX_H
#define NEATFX_NEATFX_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32) && defined(NFX_SHARED)
#  ifdef NFX_BUILDING
#    define NFX_API __declspec(dllexport)
#  else
#    define NFX_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) || defined(__clang__)
#  define NFX_API __attribute__((visibility("default")))
#else
#  define NFX_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define NFX_VERSION_MAJOR 0
#define NFX_VERSION_MINOR 1
#define NFX_VERSION_PATCH 0

/* ---------------------------------------------------------------------------------------------
 * Types
 * ------------------------------------------------------------------------------------------- */

typedef struct nfx_effect nfx_effect;
typedef struct nfx_system nfx_system;

typedef enum nfx_result {
    NFX_OK = 0,
    NFX_ERROR_IO = 1,             /* a file could not be opened, read or written */
    NFX_ERROR_PARSE = 2,          /* the bytes are not a valid effect file (syntax, field, range) */
    NFX_ERROR_VERSION = 3,        /* the effect file is from a newer format than this build reads */
    NFX_ERROR_INVALID = 4,        /* the operation does not apply (e.g. crossing two classes) */
    NFX_ERROR_ARGUMENT = 5,       /* NULL pointer, unknown class, NaN or out-of-range number */
    NFX_ERROR_OUT_OF_MEMORY = 6,  /* an allocation failed */
    NFX_ERROR_INTERNAL = 7        /* any other failure inside the library (a bug: report it) */
} nfx_result;

/* The four effect classes of the paper. */
typedef enum nfx_class {
    NFX_CLASS_GENERIC = 0,  /* particles from an emitter */
    NFX_CLASS_BEAM = 1,     /* Bezier beams from the system to its target */
    NFX_CLASS_PLANE = 2,    /* warped quads of four coplanar corners */
    NFX_CLASS_TRAIL = 3     /* particles that each drop a trail of points */
} nfx_class;

/* One drawable point: a particle, a beam curve point, a quad corner or a trail point. */
typedef struct nfx_particle {
    float x, y, z;  /* world position, units */
    float r, g, b;  /* colour, each 0..1 */
    float size;     /* billboard width (beam: ribbon width), units */
    float alpha;    /* opacity 0..1 */
} nfx_particle;

/* ---------------------------------------------------------------------------------------------
 * Library
 * ------------------------------------------------------------------------------------------- */

/* The library version, "MAJOR.MINOR.PATCH" (a static string; never free it). */
NFX_API const char* nfx_version(void);

/* The newest effect-file format version this build reads and writes (older ones load too). */
NFX_API int nfx_format_version(void);

/* A short static English name for a result code (an nfx_result: "ok", "i/o error", ...);
 * "unknown result" for other values; never NULL. */
NFX_API const char* nfx_result_string(int result);

/* ---------------------------------------------------------------------------------------------
 * Effects: load, save, breed
 * ------------------------------------------------------------------------------------------- */

/* Loads and validates a `.neatfx` file (UTF-8 path). Missing or unreadable file: NFX_ERROR_IO;
 * invalid content: NFX_ERROR_PARSE; newer format: NFX_ERROR_VERSION. *out is NULL on failure. */
NFX_API nfx_result nfx_effect_load_file(const char* path, nfx_effect** out, char* err,
                                        size_t err_size);

/* Loads and validates an effect from `size` bytes of JSON text at `data` (not NUL-terminated;
 * the bytes are copied). Errors as nfx_effect_load_file, without NFX_ERROR_IO. */
NFX_API nfx_result nfx_effect_load_memory(const void* data, size_t size, nfx_effect** out,
                                          char* err, size_t err_size);

/* Writes the effect to `path` atomically (temporary file, then rename; an old file survives a
 * failure). Unwritable path: NFX_ERROR_IO. */
NFX_API nfx_result nfx_effect_save_file(const nfx_effect* effect, const char* path, char* err,
                                        size_t err_size);

/* The effect as file text (JSON, UTF-8). Sets *length to its length in bytes (without the NUL);
 * if buf is not NULL and capacity > *length also copies it with a NUL; buf != NULL with a
 * smaller capacity writes nothing and returns NFX_ERROR_ARGUMENT. Call with buf NULL to size. */
NFX_API nfx_result nfx_effect_save_memory(const nfx_effect* effect, char* buf, size_t capacity,
                                          size_t* length, char* err, size_t err_size);

/* A new random effect of class `cls` (an nfx_class): the editor's reset of one (as
 * nfx_effect_reset_candidates with count 1: its own genes, a minimal network, no dud), drawn
 * from `seed`; the same seed gives the same effect. Unknown class: NFX_ERROR_ARGUMENT. */
NFX_API nfx_result nfx_effect_random(int cls, uint64_t seed, nfx_effect** out, char* err,
                                     size_t err_size);

/* A mutated child of `parent`: the editor's own operator (NEAT weight and structural mutation at
 * the editor's default rates; a mutation that changed nothing is followed by a weight mutation).
 * `strength` scales every part of it (perturbation size, replacement probability, structural and
 * activation rates): 1 = the editor's default step, 0.1 a small one, 0 = an unchanged genome;
 * finite, 0..100, else NFX_ERROR_ARGUMENT. Deterministic in `seed`; the child's lineage names the
 * parent. */
NFX_API nfx_result nfx_effect_mutate(const nfx_effect* parent, uint64_t seed, float strength,
                                     nfx_effect** out, char* err, size_t err_size);

/* A NEAT crossover child of `a` and `b` (genes aligned by their markings, which are the same for
 * the same structure in every file, so effects bred apart can be crossed), deterministic in `seed`;
 * it keeps a's settings and network layout and is not mutated. The two must have the same class,
 * else NFX_ERROR_INVALID. */
NFX_API nfx_result nfx_effect_cross(const nfx_effect* a, const nfx_effect* b, uint64_t seed,
                                    nfx_effect** out, char* err, size_t err_size);

/* The editor's reset: `count` new candidates of class `cls` (an nfx_class), each with its own
 * genes (shape, sizes, speed, life curves, inputs) and a minimal network, picked from a larger pool
 * of random ones to be no duds and as unlike each other as possible. Deterministic in `seed`.
 * count 1..1024, else NFX_ERROR_ARGUMENT. The caller destroys each out[i]; on failure nothing is
 * written to `out`. */
NFX_API nfx_result nfx_effect_reset_candidates(int cls, uint64_t seed, size_t count,
                                               nfx_effect** out, char* err, size_t err_size);

/* The editor's offspring of the selected parents (a kept parent is not among them): `count`
 * children picked from a pool of mutants (and, with several parents, crossovers) to differ from
 * each other and to lie about one step from their parent. `strength`: 1 is the editor's default
 * step, below 1 finer (0.5 small change), above 1 bolder (2 large); 0 gives clones. Finite and at
 * least 0 (at most 100), else NFX_ERROR_ARGUMENT; parents of different classes: NFX_ERROR_INVALID.
 * Deterministic in `seed`; the same as `neatfx offspring`. count 1..1024. The caller destroys
 * each out[i]; on failure nothing is written to `out`. */
NFX_API nfx_result nfx_effect_offspring(const nfx_effect* const* parents, size_t parent_count,
                                        size_t count, uint64_t seed, float strength,
                                        nfx_effect** out, char* err, size_t err_size);

/* How far offspring move from their parents on top of `strength`, as the editor's buttons ask. */
typedef enum nfx_steer {
    NFX_STEER_AS_SET = 0,          /* the strength's step (what nfx_effect_offspring does) */
    NFX_STEER_FINE_TUNE = 1,       /* weights only, at half the step: polish an almost-right effect */
    NFX_STEER_MORE_LIKE_THIS = 2,  /* a third of the step: close variations */
    NFX_STEER_SURPRISE_ME = 3      /* four times the step (at most 100): far jumps */
} nfx_steer;

/* nfx_effect_offspring steered by `steer` (an nfx_steer; another value: NFX_ERROR_ARGUMENT), the
 * same as `neatfx offspring --steer`. */
NFX_API nfx_result nfx_effect_offspring_steered(const nfx_effect* const* parents, size_t parent_count,
                                                size_t count, uint64_t seed, float strength, int steer,
                                                nfx_effect** out, char* err, size_t err_size);

/* A deep copy of `effect` (identical file content). */
NFX_API nfx_result nfx_effect_clone(const nfx_effect* effect, nfx_effect** out, char* err,
                                    size_t err_size);

/* Frees an effect; NULL is ignored. Systems made from it keep running. */
NFX_API void nfx_effect_destroy(nfx_effect* effect);

/* The effect's class (an nfx_class), or -1 for NULL. */
NFX_API int nfx_effect_class(const nfx_effect* effect);

/* The effect's lineage generation: 0 for a random effect, parents' max + 1 for a child; 0 for NULL. */
NFX_API uint64_t nfx_effect_generation(const nfx_effect* effect);

/* ---------------------------------------------------------------------------------------------
 * Breeder: the editor's breeding, for in-game use and for measurement
 *
 * An nfx_breeder is what the editor's session does with a designer's answers: it shows nine
 * candidates, takes which were picked (best first) and which rejected, and shows nine new ones
 * bred by the editor's operator and chosen by its designer model (the galleries answered so far,
 * the last 12 of them). For the same class, seed and answers it shows what the editor would. One
 * thread at a time per breeder; different breeders are independent. A bad argument changes
 * nothing and says why in err.
 * ------------------------------------------------------------------------------------------- */

typedef struct nfx_breeder nfx_breeder;

/* A breeding session like the editor's: it starts with a reset of nine candidates of class cls
 * (an nfx_class; another value: NFX_ERROR_ARGUMENT), deterministic in `seed`. *out is NULL on
 * failure; free it with nfx_breeder_destroy. */
NFX_API nfx_result nfx_breeder_create(int cls, uint64_t seed, nfx_breeder** out, char* err,
                                      size_t err_size);

/* Frees a breeder and the candidates it shows; NULL is ignored. */
NFX_API void nfx_breeder_destroy(nfx_breeder* b);

/* The candidates shown now (nine), borrowed until the next choose or destroy (copy one with
 * nfx_effect_clone to keep it). count: 0 for NULL; candidate: NULL for NULL or index >= count. */
NFX_API size_t nfx_breeder_count(const nfx_breeder* b);
NFX_API const nfx_effect* nfx_breeder_candidate(const nfx_breeder* b, size_t index);

/* The answer to what is shown: picked (indices, best first, at least one) and rejected
 * (indices, maybe none; rejected may be NULL when rejected_count is 0). The next nine hold the
 * first pick, unchanged, in slot 0 and eight new candidates, as the editor does by default:
 * offspring of the picks (with several, crossovers too), none close to a rejected one. strength
 * as in nfx_effect_offspring. NFX_ERROR_ARGUMENT, with nothing changed, for a NULL breeder or
 * list, no pick, an index out of range, an index given twice, a pick that is also rejected, or a
 * NaN, negative or too large strength. */
NFX_API nfx_result nfx_breeder_choose(nfx_breeder* b, const size_t* picked, size_t picked_count,
                                      const size_t* rejected, size_t rejected_count, float strength,
                                      char* err, size_t err_size);

/* ---------------------------------------------------------------------------------------------
 * Systems: play an effect
 * ------------------------------------------------------------------------------------------- */

/* A new system playing `effect` at world position (x, y, z), its randomness seeded by `seed`.
 * Allocates all particle storage now (nothing allocates while stepping). An effect that cannot
 * run gives NFX_ERROR_INVALID. */
NFX_API nfx_result nfx_system_create(const nfx_effect* effect, float x, float y, float z,
                                     uint64_t seed, nfx_system** out, char* err,
                                     size_t err_size);

/* Frees a system; NULL is ignored. */
NFX_API void nfx_system_destroy(nfx_system* sys);

/* Moves the system to world position (x, y, z). carry_particles = 0: live particles stay where
 * they are in the world (a moving emitter leaves them behind); nonzero: they move with it. */
NFX_API nfx_result nfx_system_set_position(nfx_system* sys, float x, float y, float z,
                                           int carry_particles);

/* The system's world position, units, into *x, *y, *z. */
NFX_API nfx_result nfx_system_get_position(const nfx_system* sys, float* x, float* y, float* z);

/* Beam: sets the target as an OFFSET from the system position, units (it moves with the system;
 * for a world target T at system position P pass T - P). Takes effect from the next step;
 * beams keep their state. Only beams use it. Non-finite or beyond +-1000: NFX_ERROR_ARGUMENT. */
NFX_API nfx_result nfx_system_set_target(nfx_system* sys, float dx, float dy, float dz);

/* Advances the system by `dt_seconds` of frame time. Internally it runs fixed 1/60 s steps
 * (leftover time waits for the next call; at most 15 steps per call), so any frame rate gives
 * the same motion. dt <= 0 or NaN does nothing. */
NFX_API nfx_result nfx_system_step(nfx_system* sys, float dt_seconds);

/* Back to time 0 with no particles (beams reborn), randomness reseeded with `seed`; keeps the
 * position and target. */
NFX_API nfx_result nfx_system_reset(nfx_system* sys, uint64_t seed);

/* Fills the system to its steady-state particle count at once, as if it had run for a while
 * (ages spread over their lives): a warm start, e.g. for a fire already burning. */
NFX_API nfx_result nfx_system_prefill(nfx_system* sys);

/* The system's class (an nfx_class), or -1 for NULL. */
NFX_API int nfx_system_class(const nfx_system* sys);

/* Simulated seconds since creation or the last reset (a multiple of 1/60); 0 for NULL. */
NFX_API double nfx_system_time(const nfx_system* sys);

/* Live owners: particles (generic, trail), beams, or quads (plane); 0 for NULL. */
NFX_API size_t nfx_system_count(const nfx_system* sys);

/* The most owners the system can hold at once (its settings' cap); 0 for NULL. */
NFX_API size_t nfx_system_capacity(const nfx_system* sys);

/* A 64-bit hash of the whole simulation state: equal states hash equal (determinism checks). */
NFX_API uint64_t nfx_system_state_hash(const nfx_system* sys);

/* ---------------------------------------------------------------------------------------------
 * Read-back (see the protocol at the top: NULL/0 asks for the count; else returns count written)
 * ------------------------------------------------------------------------------------------- */

/* Number of network elements now: particles (generic, trail), beam control points, or quad
 * corners (plane), i.e. what nfx_system_read_particles writes. */
NFX_API size_t nfx_system_particle_count(const nfx_system* sys);

/* The most elements nfx_system_read_particles can ever need (capacity times control points per
 * beam or 4 corners per quad): size a buffer or GPU vertex buffer once with it. 0 for NULL. */
NFX_API size_t nfx_system_particle_capacity(const nfx_system* sys);

/* Every live element as a point in world space: generic/trail particles (draw as billboards),
 * beam control points (6 per beam by default), plane quad corners (4 per quad). */
NFX_API size_t nfx_system_read_particles(const nfx_system* sys, nfx_particle* buf,
                                         size_t capacity);

/* Beam: the Bezier curve of each beam sampled at segments_per_beam + 1 evenly spaced t in [0, 1]
 * (segments clamped to 1..4096), beam after beam, so each beam is one line strip of
 * segments_per_beam + 1 points; colour, size and alpha follow the same curve. 0 for other classes. */
NFX_API size_t nfx_system_read_beam_points(const nfx_system* sys, size_t segments_per_beam,
                                           nfx_particle* buf, size_t capacity);

/* Plane: four corners per quad, counter-clockwise seen from +y (a triangle fan 0-1-2, 0-2-3),
 * quad after quad, each corner with its own colour. 0 for other classes. */
NFX_API size_t nfx_system_read_plane_corners(const nfx_system* sys, nfx_particle* buf,
                                             size_t capacity);

/* Trail: the trail points of every particle, particle after particle (the same order as
 * nfx_system_read_particles), newest first; size and alpha fade to 0 with age. 0 for other classes. */
NFX_API size_t nfx_system_read_trail_points(const nfx_system* sys, nfx_particle* buf,
                                            size_t capacity);

/* Trail: per particle, how many trail points nfx_system_read_trail_points writes for it (to cut
 * that array into one strip per particle). Count needed = nfx_system_count. */
NFX_API size_t nfx_system_read_trail_lengths(const nfx_system* sys, uint32_t* buf,
                                             size_t capacity);

#ifdef __cplusplus
}  /* extern "C" */
#endif

#endif /* NEATFX_NEATFX_H */
