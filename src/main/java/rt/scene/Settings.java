package rt.scene;

/**
 * The {@code se d s a m I} line: diffuse, specular and shadow flags, the mirror recursion
 * depth m (0 = no mirror reflection) and the ambient light intensity I.
 */
public record Settings(boolean diffuse, boolean specular, boolean shadows, long mirrorDepth, double ambient) {
    /** All on, m = 1, I = 1. */
    public static final Settings DEFAULT = new Settings(true, true, true, 1, 1.0);

    public Settings withMirrorDepth(long m) { return new Settings(diffuse, specular, shadows, m, ambient); }
    public Settings withShadows(boolean on) { return new Settings(diffuse, specular, on, mirrorDepth, ambient); }
}
