/** Control modules besides navigation: speech (say_text) and facing people with the head (face_people). */
package org.robograph.agent.control;
