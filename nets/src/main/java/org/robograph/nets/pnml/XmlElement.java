package org.robograph.nets.pnml;

import java.io.IOException;
import java.io.InputStream;
import java.io.Writer;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

/**
 * A minimal mutable XML tree (local names only) for PNML, parsed with a hardened StAX reader: no DTD, no
 * external or internal entity expansion, bounded depth. Written back indented, with escaping.
 */
final class XmlElement {
    static final int MAX_DEPTH = 64;

    final String name;
    final Map<String, String> attributes = new LinkedHashMap<>();
    final List<XmlElement> children = new ArrayList<>();
    final StringBuilder text = new StringBuilder();
    int line;

    XmlElement(String name) {
        this.name = name;
    }

    XmlElement attr(String key, Object value) {
        attributes.put(key, String.valueOf(value));
        return this;
    }

    XmlElement add(XmlElement child) {
        children.add(child);
        return child;
    }

    XmlElement add(String childName) {
        return add(new XmlElement(childName));
    }

    XmlElement text(String value) {
        text.setLength(0);
        text.append(value);
        return this;
    }

    Optional<String> attr(String key) {
        return Optional.ofNullable(attributes.get(key));
    }

    Optional<XmlElement> child(String childName) {
        return children.stream().filter(c -> c.name.equals(childName)).findFirst();
    }

    List<XmlElement> children(String childName) {
        return children.stream().filter(c -> c.name.equals(childName)).toList();
    }

    String textContent() {
        return text.toString();
    }

    /** The text of {@code <childName><text>...</text></childName>}, trimmed (PNML's label form). */
    Optional<String> label(String childName) {
        return child(childName).flatMap(c -> c.child("text")).map(t -> t.textContent().trim());
    }

    static XmlFactoryHolder factory() {
        return XmlFactoryHolder.INSTANCE;
    }

    static final class XmlFactoryHolder {
        static final XmlFactoryHolder INSTANCE = new XmlFactoryHolder();
        final XMLInputFactory input;

        private XmlFactoryHolder() {
            input = XMLInputFactory.newFactory();
            input.setProperty(XMLInputFactory.SUPPORT_DTD, false);
            input.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
            input.setProperty(XMLInputFactory.IS_REPLACING_ENTITY_REFERENCES, false);
            input.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, true);
            input.setXMLResolver((publicId, systemId, base, ns) -> {
                throw new XMLStreamException("external resource '" + systemId + "' refused");
            });
        }
    }

    static XmlElement parse(InputStream in) throws XMLStreamException {
        XMLStreamReader r = factory().input.createXMLStreamReader(in);
        try {
            Deque<XmlElement> open = new ArrayDeque<>();
            XmlElement root = null;
            while (r.hasNext()) {
                int ev = r.next();
                switch (ev) {
                    case XMLStreamConstants.DTD -> throw new XMLStreamException("DTDs are not allowed", r.getLocation());
                    case XMLStreamConstants.ENTITY_REFERENCE ->
                            throw new XMLStreamException("entity references are not allowed", r.getLocation());
                    case XMLStreamConstants.START_ELEMENT -> {
                        if (open.size() >= MAX_DEPTH) {
                            throw new XMLStreamException("elements nested deeper than " + MAX_DEPTH, r.getLocation());
                        }
                        XmlElement e = new XmlElement(r.getLocalName());
                        e.line = r.getLocation().getLineNumber();
                        for (int i = 0; i < r.getAttributeCount(); i++) {
                            e.attributes.put(r.getAttributeLocalName(i), r.getAttributeValue(i));
                        }
                        if (open.isEmpty()) {
                            root = e;
                        } else {
                            open.peek().children.add(e);
                        }
                        open.push(e);
                    }
                    case XMLStreamConstants.END_ELEMENT -> open.pop();
                    case XMLStreamConstants.CHARACTERS, XMLStreamConstants.CDATA, XMLStreamConstants.SPACE -> {
                        if (!open.isEmpty()) {
                            open.peek().text.append(r.getText());
                        }
                    }
                    default -> {
                    }
                }
            }
            if (root == null) {
                throw new XMLStreamException("no root element");
            }
            return root;
        } finally {
            r.close();
        }
    }

    void write(Writer out, int indent) throws IOException {
        String pad = "  ".repeat(indent);
        out.write(pad);
        out.write('<');
        out.write(name);
        for (Map.Entry<String, String> a : attributes.entrySet()) {
            out.write(' ');
            out.write(a.getKey());
            out.write("=\"");
            out.write(escape(a.getValue(), true));
            out.write('"');
        }
        String body = text.toString();
        if (children.isEmpty() && body.isEmpty()) {
            out.write("/>\n");
            return;
        }
        out.write('>');
        if (children.isEmpty()) {
            out.write(escape(body, false));
        } else {
            out.write('\n');
            for (XmlElement c : children) {
                c.write(out, indent + 1);
            }
            out.write(pad);
        }
        out.write("</");
        out.write(name);
        out.write(">\n");
    }

    static String escape(String s, boolean attribute) {
        StringBuilder b = new StringBuilder(s.length());
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '<' -> b.append("&lt;");
                case '>' -> b.append("&gt;");
                case '&' -> b.append("&amp;");
                case '"' -> b.append(attribute ? "&quot;" : "\"");
                case '\n' -> b.append(attribute ? "&#10;" : "\n");
                default -> b.append(c);
            }
        }
        return b.toString();
    }
}
