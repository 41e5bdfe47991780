// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file AgsColorDefaults.h
 * @brief Run when the plugin loads: virtual faces get a categorical colour map by default.
 */
#ifndef AgsColorDefaults_h
#define AgsColorDefaults_h

/// Adds, below the user's and the site's settings, categorical colour maps for arrays
/// named VirtualFaceColor (what stages 3 and 4 are coloured by) and VirtualFaceId: ParaView
/// reads them when it first colours by that name in a session.
void AgsRegisterColorDefaults();

#endif
