package rt.explain;

/**
 * A minimal streaming JSON writer (RFC 8259) for the explanation documents: compact output,
 * strings escaped (quotes, backslashes, control characters, and everything beyond ASCII as
 * {@code \}{@code uXXXX}, so the bytes are the same in any charset), doubles written so they
 * read back exactly, non-finite numbers as null. The caller nests the calls correctly.
 */
final class JsonWriter {
    private final StringBuilder out = new StringBuilder();
    /** Whether the next value or name in the current object or array needs a comma first. */
    private boolean comma;

    JsonWriter beginObject() { return open('{'); }
    JsonWriter endObject() { return close('}'); }
    JsonWriter beginArray() { return open('['); }
    JsonWriter endArray() { return close(']'); }

    /** The name of the next member of the current object. */
    JsonWriter name(String name) {
        separate();
        string(name);
        out.append(':');
        comma = false;
        return this;
    }

    JsonWriter value(String s) {
        separate();
        if (s == null) out.append("null");
        else string(s);
        comma = true;
        return this;
    }

    JsonWriter value(double v) {
        separate();
        // Double.toString gives the digits that read back as exactly v (1.0E-5 is valid JSON)
        out.append(Double.isFinite(v) ? Double.toString(v) : "null");
        comma = true;
        return this;
    }

    JsonWriter value(long v) {
        separate();
        out.append(v);
        comma = true;
        return this;
    }

    JsonWriter value(boolean v) {
        separate();
        out.append(v);
        comma = true;
        return this;
    }

    JsonWriter nullValue() {
        separate();
        out.append("null");
        comma = true;
        return this;
    }

    @Override public String toString() { return out.toString(); }

    private JsonWriter open(char c) {
        separate();
        out.append(c);
        comma = false;
        return this;
    }

    private JsonWriter close(char c) {
        out.append(c);
        comma = true;
        return this;
    }

    private void separate() {
        if (comma) out.append(',');
    }

    private void string(String s) {
        out.append('"');
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '"' -> out.append("\\\"");
                case '\\' -> out.append("\\\\");
                case '\n' -> out.append("\\n");
                case '\r' -> out.append("\\r");
                case '\t' -> out.append("\\t");
                case '\b' -> out.append("\\b");
                case '\f' -> out.append("\\f");
                default -> {
                    if (c < 0x20 || c > 0x7e) out.append(String.format("\\u%04x", (int) c));
                    else out.append(c);
                }
            }
        }
        out.append('"');
    }
}
