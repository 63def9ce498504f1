package org.robograph.nets.xml;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.net.URL;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

import javax.xml.XMLConstants;
import javax.xml.stream.Location;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import javax.xml.transform.stax.StAXSource;
import javax.xml.transform.stream.StreamSource;
import javax.xml.validation.Schema;
import javax.xml.validation.SchemaFactory;
import javax.xml.validation.Validator;

import org.xml.sax.ErrorHandler;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;

import com.ctc.wstx.api.WstxInputProperties;
import com.ctc.wstx.stax.WstxInputFactory;
import com.fasterxml.jackson.dataformat.xml.XmlFactory;

/**
 * The hardened XML layer: Jackson's {@link XmlFactory} over a Woodstox StAX factory that refuses DTDs
 * and external entities and limits depth, attributes, text and element count; and the format's XSD,
 * applied with secure processing and no external access.
 */
final class SecureXml {
    static final String NAMESPACE = "urn:robograph:net:1";
    static final String SCHEMA_RESOURCE = "robograph-net-1.xsd";
    /** Larger files are refused before parsing. */
    static final int MAX_BYTES = 16 * 1024 * 1024;
    static final int MAX_DEPTH = 32;
    static final int MAX_ATTRIBUTES = 32;
    static final int MAX_TEXT = 1024 * 1024;
    static final int MAX_ELEMENTS = 500_000;

    private static final XmlFactory FACTORY = XmlFactory.builder().xmlInputFactory(hardenedInputFactory()).build();
    private static final Schema SCHEMA = loadSchema();

    private SecureXml() {
    }

    /** A problem that stops reading (the file is not usable XML of this format). */
    static final class FatalProblem extends Exception {
        private static final long serialVersionUID = 1L;
        final int line;
        final int column;

        FatalProblem(int line, int column, String message) {
            super(message, null, false, false);
            this.line = line;
            this.column = column;
        }
    }

    private static XMLInputFactory hardenedInputFactory() {
        WstxInputFactory f = new WstxInputFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        f.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, true);
        f.setProperty(XMLInputFactory.IS_COALESCING, true);
        f.setProperty(WstxInputProperties.P_MAX_ELEMENT_DEPTH, MAX_DEPTH);
        f.setProperty(WstxInputProperties.P_MAX_ATTRIBUTES_PER_ELEMENT, MAX_ATTRIBUTES);
        f.setProperty(WstxInputProperties.P_MAX_ATTRIBUTE_SIZE, MAX_TEXT);
        f.setProperty(WstxInputProperties.P_MAX_TEXT_LENGTH, MAX_TEXT);
        f.setProperty(WstxInputProperties.P_MAX_ELEMENT_COUNT, (long) MAX_ELEMENTS);
        f.setXMLResolver((publicId, systemId, baseUri, namespace) -> {
            throw new XMLStreamException("external entity '" + systemId + "' refused");
        });
        return f;
    }

    private static Schema loadSchema() {
        URL url = SecureXml.class.getResource(SCHEMA_RESOURCE);
        if (url == null) {
            throw new IllegalStateException("schema " + SCHEMA_RESOURCE + " missing from the class path");
        }
        try (InputStream in = url.openStream()) {
            SchemaFactory sf = SchemaFactory.newInstance(XMLConstants.W3C_XML_SCHEMA_NS_URI);
            sf.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            sf.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            sf.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
            return sf.newSchema(new StreamSource(in, url.toExternalForm()));
        } catch (IOException | SAXException e) {
            throw new IllegalStateException("cannot load schema " + SCHEMA_RESOURCE, e);
        }
    }

    /** A document as bytes (its encoding declared or detected) or as text (already decoded). */
    record Input(byte[] bytes, String text) {
        static Input of(byte[] bytes) {
            return new Input(bytes, null);
        }

        static Input of(String text) {
            return new Input(null, text);
        }
    }

    private static XMLStreamReader open(Input xml) throws XMLStreamException {
        return xml.text() != null
                ? FACTORY.getXMLInputFactory().createXMLStreamReader(new StringReader(xml.text()))
                : FACTORY.getXMLInputFactory().createXMLStreamReader(new ByteArrayInputStream(xml.bytes()));
    }

    /** Parses {@code xml} into a tree of elements with their start positions. */
    static XmlNode parse(Input xml) throws FatalProblem {
        XMLStreamReader r = null;
        try {
            r = open(xml);
            Deque<XmlNode> open = new ArrayDeque<>();
            XmlNode root = null;
            XmlNode justOpened = null;
            while (r.hasNext()) {
                int event = r.next();
                if (justOpened != null) {
                    Location end = r.getLocation();
                    justOpened.tagEndLine = end.getLineNumber();
                    justOpened.tagEndColumn = end.getColumnNumber();
                    justOpened = null;
                }
                switch (event) {
                    case XMLStreamConstants.START_ELEMENT -> {
                        Location at = r.getLocation();
                        XmlNode node = new XmlNode(r.getNamespaceURI(), r.getLocalName(),
                                at.getLineNumber(), at.getColumnNumber());
                        for (int i = 0; i < r.getAttributeCount(); i++) {
                            String ns = r.getAttributeNamespace(i);
                            String local = r.getAttributeLocalName(i);
                            if (ns == null || ns.isEmpty()) {
                                node.attributes.put(local, r.getAttributeValue(i));
                            } else {
                                String prefix = r.getAttributePrefix(i);
                                node.foreignAttributes.add(prefix == null || prefix.isEmpty() ? local : prefix + ":" + local);
                            }
                        }
                        if (open.isEmpty()) {
                            root = node;
                        } else {
                            open.peek().children.add(node);
                        }
                        open.push(node);
                        justOpened = node;
                    }
                    case XMLStreamConstants.END_ELEMENT -> open.pop();
                    case XMLStreamConstants.CHARACTERS, XMLStreamConstants.CDATA, XMLStreamConstants.SPACE -> {
                        if (!open.isEmpty()) {
                            open.peek().text.append(r.getText());
                        }
                    }
                    case XMLStreamConstants.DTD -> {
                        Location at = r.getLocation();
                        throw new FatalProblem(at.getLineNumber(), at.getColumnNumber(),
                                "DOCTYPE is not allowed: net files may not use DTDs or entity declarations");
                    }
                    case XMLStreamConstants.ENTITY_REFERENCE -> {
                        Location at = r.getLocation();
                        throw new FatalProblem(at.getLineNumber(), at.getColumnNumber(),
                                "entity reference '&" + r.getLocalName() + ";' is not allowed");
                    }
                    default -> {
                        // comments, processing instructions: not part of the net
                    }
                }
            }
            if (root == null) {
                throw new FatalProblem(1, 1, "malformed XML: no root element");
            }
            return root;
        } catch (XMLStreamException e) {
            Location at = e.getLocation();
            int line = at == null ? 1 : Math.max(1, at.getLineNumber());
            int column = at == null ? 1 : Math.max(1, at.getColumnNumber());
            throw new FatalProblem(line, column, "malformed XML: " + streamMessage(e));
        } finally {
            close(r);
        }
    }

    /** Woodstox's message without its own location suffix. */
    private static String streamMessage(XMLStreamException e) {
        String message = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
        int at = message.indexOf("\n at [");
        if (at >= 0) {
            message = message.substring(0, at);
        }
        if (message.startsWith("ParseError at [")) {
            int end = message.indexOf("]\nMessage: ");
            if (end >= 0) {
                message = message.substring(end + "]\nMessage: ".length());
            }
        }
        return message.replace('\n', ' ').strip();
    }

    private static void close(XMLStreamReader r) {
        if (r != null) {
            try {
                r.close();
            } catch (XMLStreamException e) {
                // nothing held but the byte array
            }
        }
    }

    /** A schema violation at the position the validator reports (the start of the offending element). */
    record SchemaProblem(int line, int column, String message) {
    }

    /** Every violation of the format's XSD, in document order. */
    static List<SchemaProblem> schemaProblems(Input xml) {
        List<SchemaProblem> found = new ArrayList<>();
        XMLStreamReader r = null;
        try {
            r = open(xml);
            Validator validator = SCHEMA.newValidator();
            validator.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            validator.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
            validator.setErrorHandler(new ErrorHandler() {
                @Override
                public void warning(SAXParseException e) {
                    // warnings of the schema validator are about the schema, not the net
                }

                @Override
                public void error(SAXParseException e) {
                    found.add(new SchemaProblem(e.getLineNumber(), e.getColumnNumber(), schemaMessage(e)));
                }

                @Override
                public void fatalError(SAXParseException e) {
                    error(e);
                }
            });
            validator.validate(new StAXSource(r));
        } catch (XMLStreamException | SAXException | IOException e) {
            if (found.isEmpty()) {
                found.add(new SchemaProblem(1, 1, "schema validation failed: " + e.getMessage()));
            }
        } finally {
            close(r);
        }
        return found;
    }

    /** Xerces' message without the rule code and the namespace noise. */
    private static String schemaMessage(SAXParseException e) {
        String message = e.getMessage() == null ? "schema violation" : e.getMessage();
        message = message.replaceFirst("^cvc-[a-zA-Z0-9.-]+: ", "");
        message = message.replace("\"" + NAMESPACE + "\":", "");
        return message;
    }
}
