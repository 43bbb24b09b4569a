package rt.tools;

import java.io.IOException;
import java.io.OutputStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;

/**
 * The generators' output: text written to a byte stream as US-ASCII (any other character
 * as '?', as an {@code OutputStreamWriter} for US-ASCII writes it), a String at a time.
 * {@link SceneText} hands over 64 KB at once; a {@code BufferedWriter} over an
 * {@code OutputStreamWriter} took each through a char array (inflating Latin-1 bytes to
 * chars) and a charset encoder, about a third of the time of staging a big model.
 */
final class AsciiWriter extends Writer {
    private final OutputStream out;

    AsciiWriter(OutputStream out) { this.out = out; }

    @Override
    public void write(String s) throws IOException { out.write(s.getBytes(StandardCharsets.US_ASCII)); }

    @Override
    public void write(String s, int off, int len) throws IOException { write(s.substring(off, off + len)); }

    @Override
    public void write(char[] c, int off, int len) throws IOException { write(new String(c, off, len)); }

    @Override
    public Writer append(CharSequence csq) throws IOException {
        write(String.valueOf(csq));
        return this;
    }

    @Override
    public void flush() throws IOException { out.flush(); }

    @Override
    public void close() throws IOException { out.close(); }
}
