package rt.cli;

/** The documented exit statuses of {@code rt}. */
public final class ExitCode {
    /** The image was written (the input may have had warnings or errors, which were printed). */
    public static final int OK = 0;
    /** {@code --strict}: the input had warnings or errors; no image was written. */
    public static final int INPUT_REJECTED = 1;
    /** {@code compare}: some pair is not within the tolerance, differs in size or is missing. */
    public static final int DIFFERENT = 1;
    /** The command line was wrong. */
    public static final int USAGE = 2;
    /** Reading the input or writing the image failed, or the image would have gone to a terminal; {@code compare}: an image is unreadable. */
    public static final int IO = 3;
    /** A bug in rt: please report it. */
    public static final int INTERNAL = 4;

    private ExitCode() {}
}
