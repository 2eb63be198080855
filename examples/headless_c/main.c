/* headless_c: the smallest game loop over the neatfx C API, in plain C99.
 *
 *   headless_c [EFFECT.neatfx]
 *
 * Loads the effect (or, with no argument, makes a random generic one), creates a system at the
 * origin, steps it 120 frames at 1/60 s, prints the particle count every 30 frames and a final
 * line, and exits 0 on success (1 on any error, with the library's message).
 */
#include <stdio.h>
#include <stdlib.h>

#include <neatfx/neatfx.h>

int main(int argc, char** argv) {
    char err[512];
    nfx_effect* effect = NULL;
    nfx_system* sys = NULL;
    nfx_particle* particles = NULL;
    nfx_result rc;
    int frame;
    int status = 1;

    if (argc > 1)
        rc = nfx_effect_load_file(argv[1], &effect, err, sizeof err);
    else
        rc = nfx_effect_random(NFX_CLASS_GENERIC, 42u, &effect, err, sizeof err);
    if (rc != NFX_OK) {
        fprintf(stderr, "headless_c: cannot load effect (%s): %s\n", nfx_result_string(rc), err);
        return 1;
    }

    /* The system copies what it needs: the effect could be destroyed right after this call. */
    rc = nfx_system_create(effect, 0.0f, 0.0f, 0.0f, 7u, &sys, err, sizeof err);
    if (rc != NFX_OK) {
        fprintf(stderr, "headless_c: cannot create system (%s): %s\n", nfx_result_string(rc), err);
        goto done;
    }
    printf("neatfx %s: class %d, capacity %lu\n", nfx_version(), nfx_system_class(sys),
           (unsigned long)nfx_system_capacity(sys));

    /* One buffer sized for the most particles the system can ever hold, so the frame loop
     * never allocates. */
    {
        const size_t most = nfx_system_particle_capacity(sys);
        particles = (nfx_particle*)malloc(most * sizeof *particles);
        if (particles == NULL) {
            fprintf(stderr, "headless_c: out of memory\n");
            goto done;
        }

        for (frame = 1; frame <= 120; ++frame) {
            size_t n;
            nfx_system_step(sys, 1.0f / 60.0f);
            /* Size query first (NULL buffer), then read; a renderer would upload `particles`. */
            n = nfx_system_read_particles(sys, NULL, 0);
            if (n > most) n = most;
            n = nfx_system_read_particles(sys, particles, n);
            if (frame % 30 == 0)
                printf("frame %3d: t = %.3f s, %lu particles\n", frame, nfx_system_time(sys),
                       (unsigned long)n);
        }
    }

    printf("final: %lu particles after %.3f s, state hash %016llx\n",
           (unsigned long)nfx_system_particle_count(sys), nfx_system_time(sys),
           (unsigned long long)nfx_system_state_hash(sys));
    status = nfx_system_particle_count(sys) > 0 ? 0 : 1;

done:
    free(particles);
    nfx_system_destroy(sys);
    nfx_effect_destroy(effect);
    return status;
}
