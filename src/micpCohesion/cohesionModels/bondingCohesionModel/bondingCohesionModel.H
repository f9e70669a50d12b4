/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

Class
    Foam::cohesionModels::bondingCohesionModel

Group
    grpMicpCohesion

Description
    Base of the cohesion models that cement contacts (cementedBond,
    parallelBond): bonds() is true, and cement() bonds a contact whose
    grains touch (d_n > 0), that has never been bonded and that the model
    bonds at all (bondsTo, default every contact), through the model's
    makeBond(). cement() is called once per contact, when cementation is
    applied (demCloud::cement, efaPrepareSpecimen), not per time step.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef cohesionModels_bondingCohesionModel_H
#define cohesionModels_bondingCohesionModel_H

#include "cohesionModel.H"
#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactPairCoefficients.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*\
                    Class bondingCohesionModel Declaration
\*---------------------------------------------------------------------------*/

class bondingCohesionModel
:
    public cohesionModel
{
protected:

    // Protected Member Functions

        //- Does the model bond the contact g? (default: every contact)
        virtual bool bondsTo(const contactGeometry&) const
        {
            return true;
        }

        //- Make the bond of the touching, never bonded contact of particles
        //  idI and idJ in h
        virtual void makeBond
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            const label idI,
            const label idJ,
            contactHistory& h
        ) const = 0;


public:

    // Member Functions

        //- Does the model cement contacts? Yes
        virtual bool bonds() const
        {
            return true;
        }

        //- Cement the contact of particles idI and idJ if they touch
        //  (d_n > 0), have never been bonded and bondsTo(g); true if a
        //  bond was made
        virtual bool cement
        (
            const contactPairCoefficients& c,
            const contactGeometry& g,
            const label idI,
            const label idJ,
            contactHistory& h
        ) const
        {
            if
            (
                g.overlap <= 0
             || h.bond != contactHistory::bondState::none
             || !bondsTo(g)
            )
            {
                return false;
            }

            makeBond(c, g, idI, idJ, h);
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cohesionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
