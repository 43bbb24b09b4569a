package rt.parse;

/** One message about the input: {@code rts:LINE: warning|error: text}. */
public record Diagnostic(int line, Severity severity, String text) {
    public enum Severity {
        WARNING, ERROR;

        @Override public String toString() { return name().toLowerCase(java.util.Locale.ROOT); }
    }

    /** The message as printed on standard error. */
    public String format() { return "rts:" + line + ": " + severity + ": " + text; }

    @Override public String toString() { return format(); }
}
