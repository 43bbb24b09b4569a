package rt.render;

/** RTS-SPEC §3 "Two modes". */
public enum Mode {
    /** Every rule of the spec to the letter: reproduces the course's reference renders. */
    REFERENCE,
    /** Renormalised curved-triangle normals and scale-aware shadow-ray offsets. */
    PRECISE
}
