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
    Foam::demWalls

Group
    grpDemCloud

Description
    The walls of a demCloud: analytic primitives from the dictionary and
    triangulated patches of the CFD mesh, flattened into 'elements' (one
    per primitive, one per triangle) that the cloud's wall-contact list
    refers to by index.

    - plane: one-sided, unit normal pointing into the domain; optional
      'radius' limits it to a disc around 'point'.
    - tube: a finite thin-walled cylinder (two-sided: grains inside touch
      its inner face), axis through 'point' along 'axis', axial extent
      [sMin, sMax] measured from 'point'.
    - piston: a plane (disc) that moves along its normal at 'speed' until
      it has travelled 'travel' (or indefinitely if travel is absent);
      setTravel() re-targets it (the specimen preparation does).
    - patch: the faces of named patches of the CFD mesh, fan-triangulated
      once, only the faces whose bounding box meets 'bounds'. A grain
      touching several coplanar triangles of one patch wall (at a shared
      edge) gets one contact: contacts of the same grain and wall with a
      parallel normal are counted once.

    Each wall has a 'material' (default 'wall') of the contactMaterials.
    A missing patch name is a FatalIOError naming the entry.

Usage
    \verbatim
    walls
    {
        piston
        {
            type        piston;
            point       (1.3 0.025 -0.004);
            normal      (0 0 1);
            radius      0.005;          // optional disc radius
            speed       0;              // [m/s] along normal
            travel      0;              // [m], optional
        }
        tube
        {
            type        tube;
            point       (1.3 0.025 0);
            axis        (0 0 1);
            radius      0.005;
            sMin        -0.01;
            sMax        0;
        }
        bottom
        {
            type        patch;
            patches     (bottom bottomWindow);
            bounds      (1.28 0 -0.001) (1.4 0.05 0.003);
        }
    }
    \endverbatim

SourceFiles
    demWalls.C

\*---------------------------------------------------------------------------*/

#ifndef demWalls_H
#define demWalls_H

#include "dictionary.H"
#include "DynamicList.H"
#include "boundBox.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polyMesh;
class contactMaterials;

/*---------------------------------------------------------------------------*\
                          Class demWalls Declaration
\*---------------------------------------------------------------------------*/

class demWalls
{
public:

    // Public Data Types

        //- Kind of a wall element
        enum class elementType : unsigned char
        {
            plane,
            tube,
            triangle
        };

        //- One wall element
        struct element
        {
            elementType type;
            //- Plane: point; tube: axis point; triangle: vertex a
            vector p0;
            //- Plane: unit normal; tube: unit axis; triangle: vertex b
            vector p1;
            //- Triangle: vertex c
            vector p2;
            //- Plane: disc radius (VGREAT if unbounded); tube: radius
            scalar radius;
            //- Tube: axial extent from p0
            scalar sMin;
            scalar sMax;
            //- Material index in the contactMaterials
            label material;
            //- Index of the named wall it belongs to
            label wall;
        };


private:

    // Private Data

        //- Names of the walls (dictionary order)
        wordList names_;

        //- Flattened elements
        DynamicList<element> elements_;

        //- Per named wall: moving speed along the normal (pistons) [m/s]
        List<scalar> speed_;

        //- Per named wall: travel still to go (pistons; VGREAT: unlimited)
        List<scalar> remaining_;

        //- Per named wall: travel done so far [m]
        List<scalar> travelled_;

        //- Per named wall: is it a patch (triangulated) wall?
        List<bool> isPatch_;

        //- Per named wall: the first element
        labelList start_;

        //- Per named wall: the number of elements
        labelList count_;


    // Private Member Functions

        //- Closest point of the triangle (a, b, c) to x (Ericson 2005,
        //  Real-Time Collision Detection, 5.1.5)
        static vector closestPointOnTriangle
        (
            const vector& x,
            const vector& a,
            const vector& b,
            const vector& c
        );


public:

    // Constructors

        //- Construct from the 'walls' dictionary; mesh may be null (then
        //  a patch wall is a FatalIOError)
        demWalls
        (
            const dictionary& dict,
            const contactMaterials& materials,
            const polyMesh* meshPtr
        );


    // Member Functions

        //- Number of elements
        label size() const
        {
            return elements_.size();
        }

        //- The elements
        const UList<element>& elements() const
        {
            return elements_;
        }

        //- Names of the walls
        const wordList& names() const
        {
            return names_;
        }

        //- Index of the named wall; -1 if absent
        label findWall(const word& name) const;

        //- Is the named wall a triangulated patch?
        bool isPatch(const label walli) const
        {
            return isPatch_[walli];
        }

        //- Velocity of an element [m/s]
        inline vector velocity(const element& e) const
        {
            if (e.type == elementType::plane && remaining_[e.wall] > 0)
            {
                return speed_[e.wall]*e.p1;
            }
            return Zero;
        }

        //- Set the wall's speed and the travel still to go (pistons)
        void setMotion(const label walli, const scalar speed, scalar travel);

        //- Travel done so far by a piston [m]
        scalar travelled(const label walli) const
        {
            return travelled_[walli];
        }

        //- Travel still to go (0 when the piston has stopped) [m]
        scalar remaining(const label walli) const
        {
            return remaining_[walli];
        }

        //- Current point of a plane/piston wall
        const vector& point(const label walli) const
        {
            return elements_[start_[walli]].p0;
        }

        //- Move the pistons by one time step
        void move(const scalar deltaT);

        //- Restore piston state (restart)
        void setState
        (
            const label walli,
            const vector& point,
            const scalar speed,
            const scalar remaining,
            const scalar travelled
        );

        //- Speed of a wall [m/s]
        scalar speed(const label walli) const
        {
            return speed_[walli];
        }

        //- Distance-based contact test of a sphere centre x with element e:
        //  true if the distance to the wall is below reach, with the
        //  closest wall point and the unit normal from the wall to x
        inline bool near
        (
            const element& e,
            const vector& x,
            const scalar reach,
            vector& wallPoint,
            vector& wallNormal,
            bool& interior
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "demWallsI.H"

#endif

// ************************************************************************* //
