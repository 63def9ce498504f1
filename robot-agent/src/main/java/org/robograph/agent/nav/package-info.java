/** Navigation: the map, occupancy grid, A* planner and path follower (pure), and the localize, navigator and follow_path modules. */
package org.robograph.agent.nav;
