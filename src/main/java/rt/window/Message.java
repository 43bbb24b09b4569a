package rt.window;

import rt.parse.Diagnostic.Severity;

/**
 * One message as the window lists it.
 *
 * @param location {@code FILE:LINE} (or {@code rts:LINE}; just {@code FILE} for a file that could not be read)
 * @param text the whole message as standard error has it: {@code FILE:LINE: severity: text}
 * @param sourceLine the text of that line as it was read, "" when there is none
 */
record Message(Severity severity, String location, String text, String sourceLine) {}
