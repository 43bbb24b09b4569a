package rt.parse;

/**
 * One message about the input. {@code line} counts the lines of the whole (concatenated) input;
 * {@link #format(SourceMap)} names it as the user's file and line. A message that refers to
 * another line (where a model was opened, or first defined) names it in its text as
 * {@code line N}, N counted over the whole input, and gives N as {@code seeLine}, so that
 * {@link #format(SourceMap)} can name that line in its own file too (0: no other line).
 */
public record Diagnostic(int line, Severity severity, String text, int seeLine) {
    public Diagnostic(int line, Severity severity, String text) { this(line, severity, text, 0); }

    public enum Severity {
        WARNING, ERROR;

        @Override public String toString() { return name().toLowerCase(java.util.Locale.ROOT); }
    }

    /** The message as printed for standard input: {@code rts:LINE: severity: text}. */
    public String format() { return format(SourceMap.standardInput()); }

    /** The message naming its line as {@code sources} places it: {@code FILE:LINE: severity: text}. */
    public String format(SourceMap sources) { return sources.locate(line) + ": " + severity + ": " + text(sources); }

    /** The text with its reference to another line as {@code sources} places it: {@code line K} in the same file, else {@code line K of FILE}. */
    public String text(SourceMap sources) {
        if (seeLine <= 0 || !sources.isFiles()) return text;
        return text.replaceFirst("\\bline " + seeLine + "(?!\\d)", java.util.regex.Matcher.quoteReplacement(sources.refer(seeLine, line)));
    }

    @Override public String toString() { return format(); }
}
